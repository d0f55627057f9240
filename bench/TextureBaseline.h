// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The classical keypoint pipeline the texture-marker detector is timed against, as in the
// textbook and the course's examples: SIFT on the whole frame -> FLANN matching -> keep the
// matches closer than 3x the smallest distance -> RANSAC homography -> the reference's
// corners and centre through it. No refinement, no verification.

#include <functional>

#include <opencv2/core.hpp>

#include <vservo/features/MarkerDetection.h>

namespace vservo::bench {

/// The baseline for one reference artwork (its SIFT keypoints are computed here, once).
std::function<MarkerDetection(const cv::Mat &)> classical_texture_baseline(const cv::Mat &reference);

}  // namespace vservo::bench
