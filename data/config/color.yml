%YAML:1.0
# Colour-marker detector (vservo detect --marker color --config FILE).
# These are the compiled-in defaults (src/features/ColorMarkerParams.h explains each one);
# a key left out keeps its default. The same values serve every real sequence.

# Coarse scan: one sample every scan_step pixels.
scan_step: 4

# Colour classes by channel ratios (invariant to the brightness of the light).
red_over_green: 1.7
red_over_blue: 1.7
blue_over_green: 1.35
blue_over_red: 1.35
plate_green_over_red: 1.2
plate_green_over_blue: 1.0
min_level: 20

# Disc blobs (areas in full-resolution pixels).
min_disc_area: 150.0
max_disc_area: 80000.0
min_axis_ratio: 0.25
min_fill: 0.8
max_fill: 1.2

# Plate test: fraction of a ring at ring_scale disc radii that must be plate-coloured.
ring_scale: 1.45
min_ring_plate_fraction: 0.75

# The four discs together.
max_area_ratio: 4.0
min_spacing_ratio: 1.8
max_spacing_ratio: 4.5

# Sub-pixel centres.
min_contrast: 12.0
area_tolerance: 0.35
max_area_spread: 1.2
perspective_correction: 1
