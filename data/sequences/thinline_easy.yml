%YAML:1.0
# Synthetic sequence: thinline marker, easy (vservo synth --marker thinline --spec data/sequences/thinline_easy.yml --out DIR).
# Format: data/sequences/README.md. Moderate poses, even light, a clean camera.
description: "thinline marker, easy: moderate poses, even lighting, mild noise"
frames: 40
seed: 21
cycles: 1.5
background: default
u_px: [400, 624]
v_px: [310, 458]
distance_m: [0.45, 0.75]
roll_deg: [-40, 40]
tilt_x_deg: [-20, 20]
tilt_y_deg: [-20, 20]
gain: [0.85, 1.15]
gradient: [0, 0.1]
blur_sigma_px: [0, 0.6]
noise_sigma: [1, 2]
