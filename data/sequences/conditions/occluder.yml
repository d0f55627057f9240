%YAML:1.0
# One hard condition on its own: an opaque rectangle over the marker in every frame, its side
# 20-50 % of the marker's (4-25 % of the plate's area), anywhere on the plate's inner 80 %
# (rendered for every marker by make run-synth). Format: ../README.md.
description: "an occluder over up to 25 % of the plate in every frame"
frames: 40
seed: 47
cycles: 1.5
background: clutter
u_px: [360, 664]
v_px: [280, 488]
distance_m: [0.4, 0.85]
roll_deg: [-180, 180]
tilt_x_deg: [-35, 35]
tilt_y_deg: [-35, 35]
gain: [0.8, 1.2]
noise_sigma: 2
occlusion_probability: 1
occlusion_size: [0.2, 0.5]
