%YAML:1.0
# One hard condition on its own: motion blur up to 20 px in any direction (rendered for every
# marker by make run-synth: out/synth/<marker>_motion_blur). Format: ../README.md.
description: "motion blur 0-20 px, moderate poses and light"
frames: 40
seed: 31
cycles: 2.5
background: clutter
u_px: [380, 644]
v_px: [300, 468]
distance_m: [0.45, 0.8]
roll_deg: [-180, 180]
tilt_x_deg: [-30, 30]
tilt_y_deg: [-30, 30]
gain: [0.8, 1.2]
motion_blur_px: [0, 20]
noise_sigma: 2
