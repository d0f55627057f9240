%YAML:1.0
# One hard condition on its own: a strong illumination gradient across the marker (one edge lit
# 1.6-1.9 times, the opposite 0.1-0.4 times the mean; its direction turns over the sequence),
# rendered for every marker by make run-synth. Format: ../README.md.
description: "strong illumination gradient 0.6-0.9"
frames: 40
seed: 89
cycles: 2
background: clutter
u_px: [360, 664]
v_px: [280, 488]
distance_m: [0.4, 0.85]
roll_deg: [-180, 180]
tilt_x_deg: [-35, 35]
tilt_y_deg: [-35, 35]
gain: [0.7, 1.3]
gradient: [0.6, 0.9]
noise_sigma: 2
