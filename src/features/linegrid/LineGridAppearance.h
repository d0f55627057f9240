// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The appearance test of a line-grid hypothesis: does the image, seen through the homography,
// look like the marker's artwork? Every stripe must be dark with white plate on both sides, and
// the plate inside the reference rectangle must be free of other dark lines. The extra line
// (2a) or the bar (2b) makes the pattern asymmetric, so the test also picks the orientation.

#include <opencv2/core.hpp>

#include <vservo/features/linegrid/GreySampler.h>
#include <vservo/features/linegrid/LineGridMarker.h>
#include <vservo/features/linegrid/LineGridParams.h>
#include <vservo/features/linegrid/StripeInk.h>

namespace vservo {

/// The smallest stripe contrast (plate - stripe) / plate over the marker's stripes when every
/// check passes, otherwise a negative number. `window` (image px) is how far a stripe may lie
/// from where H puts it. With StripeReading::ink a stripe's contrast is its ink width over its
/// predicted width (params.min_ink_fraction..max_ink_fraction), read within
/// params.max_blur_px beyond its edges, and the probes keep clear of each stripe's blurred spread.
/// With `occluders` as well, up to params.max_occluded_share of a stripe's places may be hidden
/// and an extra line must show on two of a family's three probes (an occluder's corner clips one).
double appearance_score(const GreySampler &image, const LineGridMarker &marker, const cv::Matx33d &artwork_to_image,
                        const LineGridParams &params, double window, StripeReading reading = StripeReading::edges,
                        bool occluders = false);

}  // namespace vservo
