// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Quadrilaterals formed by two pairs of stripe candidates: the hypotheses for the marker's
// reference rectangle.

#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include <vservo/features/linegrid/LineGridParams.h>
#include <vservo/features/linegrid/StripeCandidates.h>

namespace vservo {

/// Four corners, clockwise as seen in the image (y down): each is the crossing of two
/// candidates, and consecutive corners share a candidate.
struct StripeQuad {
  std::array<cv::Point2d, 4> corners;
  /// Whether the side from corner k to corner k+1 is a wide candidate.
  std::array<bool, 4> wide_side{};
};

/// Every convex quadrilateral whose four corners are crossings of candidates inside both
/// candidates' support (or within `corner_reach` px beyond it: an occluder over a corner), where
/// the two candidates of each pair do not cross each other within twice params.max_line_gap (the
/// lines of one family are parallel on the plate), with sides of at least params.min_side and
/// exactly `wide_sides` wide candidates among its sides.
std::vector<StripeQuad> stripe_quads(const std::vector<StripeCandidate> &candidates, const cv::Size &image_size,
                                     const LineGridParams &params, int wide_sides, double corner_reach);

}  // namespace vservo
