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
  /// Where the printed lines run on the artwork (they reach the plate's border).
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

/// Stripes at least this wide (artwork px) are searched as wide stripes (the 2b bar: 35.5;
/// the thin lines: 2.0 and 6.9).
constexpr double kWideStripeWidth = 15.0;
inline bool is_wide(const Stripe &stripe) { return stripe.width >= kWideStripeWidth; }

/// Marker 2a: vertical lines x = 36.503, 71.72 (the orientation line), 212.497 and horizontal
/// lines y = 36.503, 212.497, all 2 artwork pixels wide (ground-truth README, Marker2a.ppm).
LineGridMarker thin_line_marker();

/// Marker 2b: a bar from x = 34.26 to 69.72 (centreline 51.99), thin lines x = 212.54,
/// y = 36.46 and y = 212.54, 6.9 artwork pixels wide.
LineGridMarker thick_line_marker();

}  // namespace vservo
