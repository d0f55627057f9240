// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The textured marker's reference points: the corners and the centre of whatever picture the
// plate carries.

#include <array>

#include <opencv2/core.hpp>

namespace vservo::texture_marker {

/// p1..p4 the corners (0,0), (W,0), (W,H), (0,H) of a W x H artwork, then its centre
/// (W/2, H/2), in artwork pixels: for the 250 x 250 Marker3 artwork the ground-truth README's
/// definition.
std::array<cv::Point2d, 5> artwork_points(const cv::Size &artwork_size);

}  // namespace vservo::texture_marker
