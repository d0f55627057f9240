// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Affine-simulated views of a planar artwork (the idea of ASIFT): the artwork as a camera
// tilted by acos(1/t) would see it, for keypoints that a tilt-sensitive detector (ORB) finds
// again on strongly tilted plates.

#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <vservo/features/texture/KeypointFeatures.h>

namespace vservo {

/// Keypoints of `grey` seen under `directions` tilts of factor `tilt` (t = 2: 60 degrees),
/// the tilt axis turned by 180 / directions degrees from one view to the next. Each view is
/// the image rotated by the direction, then compressed by 1/t across it (INTER_AREA, which
/// also low-passes); its keypoints are `extractor`'s strongest `max_keypoints`, their
/// positions mapped back into `grey`'s pixel grid (descriptors stay those of the view).
/// One set per view, in the order of the directions.
std::vector<KeypointSet> tilted_view_keypoints(const cv::Mat &grey, double tilt, int directions,
                                               cv::Feature2D &extractor, int max_keypoints);

}  // namespace vservo
