// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Coarse search of the line-grid detector: long straight dark stripes (dark with brighter
// image on both sides) in a downsampled frame.

#include <vector>

#include <opencv2/core.hpp>

#include <vservo/features/linegrid/LineGridParams.h>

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

/// The coarse search's images, kept from frame to frame so that a frame allocates nothing (fresh
/// buffers of this size cost page faults on every frame). One set per detector (not shared
/// across threads).
struct StripeSearchBuffers {
  struct Level {
    cv::Mat blackhat;  ///< CV_8U, closing minus image: how much darker than its surroundings
    cv::Mat mask;      ///< CV_8U, 255 where the black-hat exceeds the threshold
    cv::Mat support;   ///< the mask dilated by one pixel: what a line's support is walked on
    cv::Mat gx, gy, product, jxx, jxy, jyy;  ///< CV_32F, the structure tensor
    cv::Mat votes;     ///< CV_32S, the oriented Hough accumulator
  };
  std::vector<cv::Mat> pyramid;  ///< pyramid[k]: the frame halved k + 1 times
  int pyramid_levels = 0;        ///< how many entries of `pyramid` belong to the current frame
  Level thin, wide;              ///< the thin- and wide-stripe searches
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
std::vector<StripeCandidate> find_stripe_candidates(const cv::Mat &grey, const LineGridParams &params,
                                                    StripeSearchBuffers &buffers);

/// The search of the robust pass: stripes as short as params.robust_min_line_length (a far
/// plate), and the thin ones searched twice, as above and with a wider black-hat kernel, a lower
/// threshold and a lower contrast (LineGridParams::blur_*: lines that motion blur or defocus
/// spread over many pixels and whose peak darkness they lowered); at most params.max_lines of each.
std::vector<StripeCandidate> find_robust_stripe_candidates(const cv::Mat &grey, const LineGridParams &params,
                                                            StripeSearchBuffers &buffers);

}  // namespace vservo
