// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Applying a plane homography to a point: shared by every detector and the renderer's ground truth.

#include <opencv2/core.hpp>

namespace vservo {

/// H * (p, 1), dehomogenised.
cv::Point2d apply_homography(const cv::Matx33d &H, const cv::Point2d &p);

}  // namespace vservo
