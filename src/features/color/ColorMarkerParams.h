// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Parameters of the colour-marker detector (marker 1: one red and three blue discs on a
// green plate). The defaults work on every real sequence; data/config/color.yml lists them.

#include <string>

#include <vservo/core/ParameterFile.h>

namespace vservo {

struct ColorMarkerParams {
  /// Coarse scan: one sample every `scan_step` pixels in x and y. 4 reads 1/16 of the frame
  /// and still gives the smallest accepted disc (min_disc_area) about 10 samples.
  int scan_step = 4;

  /// Colour classes are ratios of channels (chromaticity), so a brighter or darker light,
  /// which scales R, G and B alike, changes no class. Red disc: R > red_over_green * G and
  /// R > red_over_blue * B. The real red discs measure R/G >= 2.3, R/B >= 2.8.
  double red_over_green = 1.7;
  double red_over_blue = 1.7;
  /// Blue disc: B > blue_over_green * G and B > blue_over_red * R (real discs: B/G >= 1.6, B/R >= 1.7).
  double blue_over_green = 1.35;
  double blue_over_red = 1.35;
  /// Green plate: G > plate_green_over_red * R and G > plate_green_over_blue * B
  /// (real plate: G/R >= 1.4, G/B >= 1.07 in the brightest light).
  double plate_green_over_red = 1.2;
  double plate_green_over_blue = 1.0;
  /// The dominant channel must reach this level: very dark pixels have no reliable colour.
  int min_level = 20;

  /// Accepted disc areas in full-resolution pixels (the real discs: 1200..12000).
  double min_disc_area = 150.0;
  double max_disc_area = 80000.0;
  /// Minor / major axis of a disc's ellipse; lower means seen too obliquely to be trusted.
  double min_axis_ratio = 0.25;
  /// Area / area of the moment ellipse: 1 for a filled ellipse, off for ragged or hollow blobs.
  double min_fill = 0.8;
  double max_fill = 1.2;

  /// The plate test: samples on an ellipse `ring_scale` times the disc's (the gap to the next
  /// disc spans 1.0..1.97 disc radii on the artwork), of which at least this fraction must be
  /// plate-coloured. This is what rejects red and blue objects that are not on the plate.
  double ring_scale = 1.45;
  double min_ring_plate_fraction = 0.75;

  /// The four discs: largest / smallest area, and centre spacing / disc radius (2.97 on the artwork).
  double max_area_ratio = 4.0;
  double min_spacing_ratio = 1.8;
  double max_spacing_ratio = 4.5;

  /// Sub-pixel stage: minimum green-level difference between plate and disc.
  double min_contrast = 12.0;
  /// Measured disc area / the area the fitted homography predicts must lie within 1 +- this.
  double area_tolerance = 0.35;
  /// ... and the four discs' ratios within this factor of each other. Blur and thresholds change
  /// every disc's area alike; a disc partly hidden loses area alone, and its centroid, off its
  /// centre, would bend the fit.
  double max_area_spread = 1.2;
  /// Correct the ellipse-centroid bias of perspective (projected circle centre, as the ground truth).
  bool perspective_correction = true;
};

/// The defaults, replaced by the keys of the YAML file `path` (cv::FileStorage; empty path: no
/// file), then by `overrides` ({"scan_step", "2"}). An unknown key, a value of the wrong type or
/// out of range throws std::runtime_error naming the file and the key.
ColorMarkerParams load_color_marker_params(const std::string &path, const ParameterOverrides &overrides = {});

/// Field-by-field equality (used to check that the shipped YAML matches the defaults).
bool operator==(const ColorMarkerParams &a, const ColorMarkerParams &b);

/// Throws std::invalid_argument naming the first inconsistent field.
void validate(const ColorMarkerParams &params);

}  // namespace vservo
