%YAML:1.0
# Synthetic sequence: color marker, hard (vservo synth --marker color --spec data/sequences/color_hard.yml --out DIR).
# Format: data/sequences/README.md. Strong tilt, motion blur, a moving illumination gradient
# and gain change, sensor noise, JPEG, a cluttered background, occluders over the marker in
# some frames, and the marker pushed onto the image border in others (those have visible=0
# when a reference point leaves the image).
description: "color marker, hard: strong tilt, motion blur, light gradient and gain change, noise, clutter, occlusion, out of view"
frames: 50
seed: 12
cycles: 2
background: clutter
u_px: [330, 694]
v_px: [250, 518]
distance_m: [0.4, 0.9]
roll_deg: [-180, 180]
tilt_x_deg: [-45, 45]
tilt_y_deg: [-45, 45]
gain: [0.35, 1.8]
gradient: [0.1, 0.6]
gamma: [0.7, 1.4]
blur_sigma_px: [0.3, 1.5]
motion_blur_px: [0, 12]
noise_sigma: [3, 10]
jpeg_quality: [60, 95]
occlusion_probability: 0.2
occlusion_size: [0.12, 0.3]
out_of_view_probability: 0.12
