// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Sub-pixel refinement of a line-grid stripe: cuts across the stripe's image at regular
// intervals, locates both edges on each cut (the extrema of opposite sign of the profile's
// derivative, with parabolic interpolation), takes their midpoint, and fits a straight line to
// the midpoints. The centreline of a thin line and of the thick bar alike is the mean of its
// two edges, which blur and exposure shift by the same amount in opposite directions.

#include <optional>

#include <opencv2/core.hpp>

#include <vservo/features/linegrid/GreySampler.h>
#include <vservo/features/linegrid/LineGridMarker.h>
#include <vservo/features/linegrid/LineGridParams.h>
#include <vservo/features/linegrid/StripeInk.h>

namespace vservo {

/// A line a*x + b*y + c = 0 in image pixels, with a^2 + b^2 = 1.
using ImageLine = cv::Vec3d;

/// The centreline of `marker.stripes[index]`, searched within `search` image px of where the
/// homography puts each edge, from cuts `spacing` image px apart. nullopt when fewer than
/// params.min_profile_fraction of the cuts find both edges. With StripeReading::ink each cut's
/// point of a thin stripe (not is_wide) is the centroid of the stripe's ink instead (StripeInk.h), read within
/// params.max_blur_px beyond the search on a first round, then within three quarters of the
/// stripe's median blurred spread: blur spreads a line symmetrically, so its centroid stays.
std::optional<ImageLine> refine_stripe(const GreySampler &image, const LineGridMarker &marker, int index,
                                       const cv::Matx33d &artwork_to_image, double search, double spacing,
                                       const LineGridParams &params, StripeReading reading = StripeReading::edges);

/// The intersection of two image lines; nullopt when they are (nearly) parallel.
std::optional<cv::Point2d> intersect(const ImageLine &a, const ImageLine &b);

}  // namespace vservo
