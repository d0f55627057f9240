%YAML:1.0
# Textured-picture detector (vservo detect --marker texture [--reference IMG] --config FILE).
# These are the compiled-in defaults (src/features/TextureMarkerParams.h explains each one);
# a key left out keeps its default. The same values serve every real sequence.

# The reference artwork; "" = visp-images-data Klimt. The real sequences need
# --reference ../shared/data/markers/Marker3.ppm (given by path, never copied here).
reference: ""

# Keypoints: orb, akaze or sift (README: "Textured marker and AprilTag" compares them).
features: "orb"
detection_scale: 0.5
retry_scale: 0.75
frame_keypoints: 1000
retry_keypoints: 3000
reference_keypoints: 1000
retry_tilt_directions: 4
reference_side_px: 250.0
ratio: 0.8

# RANSAC homography on the matches.
ransac_threshold_px: 4.0
min_inliers: 12
min_inlier_ratio: 0.2

# Sub-pixel alignment (KLT on the plate) and its checks.
detect_klt_levels: 3
track_klt_levels: 4
min_tracked_fraction: 0.5
min_correlation: 0.4
max_refinement_shift_px: 30.0

# Shape of the marker's quadrilateral.
min_side_px: 24.0
min_angle_deg: 25.0
