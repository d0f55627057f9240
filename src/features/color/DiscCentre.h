// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Sub-pixel centre of one disc on the plate.

#include <optional>

#include <opencv2/core.hpp>

#include <vservo/features/color/ColorMarkerParams.h>
#include <vservo/features/color/DiscBlob.h>

namespace vservo {

/// Refines a coarse disc blob on the full-resolution green channel of `image` (CV_8UC3 BGR):
/// the centroid of a soft membership weight that runs linearly from 0 at the local plate
/// level to 1 at the disc level. The result is the centre of the disc's image ellipse (not
/// the projected circle centre: see fit_color_marker). nullopt when the contrast is too low
/// or the disc's neighbourhood leaves the image, since a cut disc has a biased centroid.
std::optional<DiscBlob> refine_disc(const cv::Mat &image, const DiscBlob &coarse, const ColorMarkerParams &params);

}  // namespace vservo
