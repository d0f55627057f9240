%YAML:1.0
# One hard condition on its own: illumination gain 0.3 with the sensor noise of a dark frame
# (rendered for every marker by make run-synth). Format: ../README.md.
description: "low light: gain 0.3, noise 3, gamma 0.8-1.2"
frames: 40
seed: 73
cycles: 2
background: clutter
u_px: [340, 684]
v_px: [270, 498]
distance_m: [0.4, 0.9]
roll_deg: [-180, 180]
tilt_x_deg: [-40, 40]
tilt_y_deg: [-40, 40]
gain: 0.3
gamma: [0.8, 1.2]
noise_sigma: 3
