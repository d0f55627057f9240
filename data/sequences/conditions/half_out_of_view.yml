%YAML:1.0
# One hard condition on its own: the plate's centre on an image border in every frame, so that
# about 40-60 % of the plate is in view (rendered for every marker by make run-synth; every
# frame is visible=0, the table counts those with at least half of the plate in view).
# Format: ../README.md.
description: "the plate half out of view in every frame"
frames: 40
seed: 59
cycles: 2
background: clutter
distance_m: [0.45, 0.8]
roll_deg: [-180, 180]
tilt_x_deg: [-30, 30]
tilt_y_deg: [-30, 30]
gain: [0.8, 1.2]
noise_sigma: 2
out_of_view_probability: 1
