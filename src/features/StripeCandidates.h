#pragma once
// Coarse search of the line-grid detector: long straight dark stripes (dark with brighter
// image on both sides) in a downsampled frame.

#include <vector>

#include <opencv2/core.hpp>

#include "features/LineGridParams.h"

namespace vservo {

/// A stripe found by the coarse search, in full-resolution pixels of the searched image.
struct StripeCandidate {
  cv::Point2d origin;     ///< a point on the stripe's centreline
  cv::Point2d direction;  ///< unit vector along the stripe
  double begin = 0.0;     ///< the stripe's support: origin + t * direction, t in [begin, end]
  double end = 0.0;
  double width = 0.0;
  double contrast = 0.0;  ///< (side - stripe) / side, the darker side, median along the stripe
  bool wide = false;      ///< found by the wide-stripe search (LineGridParams::wide_search_level)

  cv::Point2d at(double t) const { return origin + t * direction; }
  double length() const { return end - begin; }
};

/// Black-hat (dark structures narrower than the kernel) -> threshold -> a Hough transform in
/// which each pixel votes only near its own structure-tensor orientation (a few bins instead of
/// all 180: that is what keeps it well under a millisecond on cluttered frames) -> peaks ->
/// each peak's longest run of support and its width measured across the mask -> a line fit
/// to the black-hat in that band, and the support trimmed to its stretch darker than the image
/// on both sides by params.min_stripe_contrast (full resolution), in turns until the trim
/// settles -> kept when that stretch is at least params.min_line_length long. At most
/// params.max_lines thin stripes (strongest by length times contrast) and, when the wide
/// search is on, params.max_wide_lines wide ones that duplicate no other wide one.
/// `grey` is CV_8UC1.
std::vector<StripeCandidate> find_stripe_candidates(const cv::Mat &grey, const LineGridParams &params);

}  // namespace vservo
