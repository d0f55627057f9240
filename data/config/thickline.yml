%YAML:1.0
# Line-grid detector, marker 2b (thick bar and thin lines) (vservo detect --marker thickline --config FILE).
# These are the compiled-in defaults (src/features/LineGridParams.h explains each one);
# a key left out keeps its default. The same values serve every real sequence.
# Lengths are in full-resolution image pixels unless the name says otherwise.

# Coarse search: black-hat (dark stripes) on the frame downsampled 2^level times.
search_level: 2
blackhat_kernel: 5
wide_search_level: 3
wide_blackhat_kernel: 11
blackhat_threshold: 14.0
min_line_length: 96.0
max_line_gap: 16.0
max_lines: 32
max_wide_lines: 16
min_crossing_angle_deg: 20.0
min_side: 40.0

# Appearance test of each hypothesis (and of the refined result).
verify_window: 3.0
min_stripe_contrast: 0.25
max_unexpected_dark_run: 1.5

# Sub-pixel refinement of the four reference stripes.
edge_search: 4.0
final_edge_search: 1.5
edge_search_width_share: 0.25
profile_spacing: 2.0
max_profiles: 64
min_edge_gradient: 4.0
min_profile_fraction: 0.4
max_refinement_shift: 16.0

# The robust pass (tried when the sharp one finds nothing; blur, occluders): coarse search,
# ink-based appearance test and refinement, the model check, hidden corners and occluded probes.
blur_blackhat_kernel: 9
blur_blackhat_threshold: 6.0
blur_min_stripe_contrast: 0.04
max_blur_px: 12.0
min_ink_fraction: 0.3
max_ink_fraction: 2.0
max_model_residual: 1.0
max_hidden_corner_gap: 80.0
max_occluded_share: 0.5
robust_min_line_length: 48.0
