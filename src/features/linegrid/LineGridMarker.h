// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The artwork of the line-grid markers: straight dark stripes on a white plate. One
// description serves both markers (2a: five thin lines; 2b: a thick bar and three thin lines),
// so the detector itself knows nothing about which marker it looks for.

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo {

/// A dark stripe of the artwork, in artwork pixel coordinates (250 x 250, (0,0) = centre of the
/// top-left pixel). A vertical stripe is the set x in [center - width/2, center + width/2].
struct Stripe {
  bool vertical = true;
  double center = 0.0;
  double width = 0.0;
};

struct LineGridMarker {
  std::string name;
  std::vector<Stripe> stripes;
  /// The stripes whose centrelines bound the reference rectangle: left (through p1 and p4),
  /// top (p1 p2), right (p2 p3), bottom (p3 p4). Indices into `stripes`.
  std::array<int, 4> reference_stripes{};
  /// Where the printed lines run on the artwork: from line_begin to line_end along their
  /// length, every line alike.
  double line_begin = 0.0;
  double line_end = 250.0;

  /// p1..p4: the reference rectangle's corners, clockwise as seen in the image (y down).
  std::array<cv::Point2d, 4> reference_points() const;
  /// The centre the ground truth reports: the mean of the four reference points.
  cv::Point2d center() const;
  /// The reference stripe of side k of the reference rectangle (from p_k to p_k+1): top,
  /// right, bottom, left.
  const Stripe &side_stripe(int k) const;
};

/// Stripes at least this wide (artwork px) are searched as wide stripes (the 2b bar; not the
/// thin lines of either marker).
constexpr double kWideStripeWidth = 15.0;
inline bool is_wide(const Stripe &stripe) { return stripe.width >= kWideStripeWidth; }

/// Marker 2a: three vertical lines (the middle one the orientation line) and two horizontal
/// ones, all thin, where the ground-truth README and Marker2a.ppm put them.
LineGridMarker thin_line_marker();

/// Marker 2b: a vertical bar (its centreline the left reference line), a thin vertical line
/// and two thin horizontal ones, where the ground-truth README and Marker2b.ppm put them.
LineGridMarker thick_line_marker();

}  // namespace vservo
