// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/Homography.h>

namespace vservo {

cv::Point2d apply_homography(const cv::Matx33d &H, const cv::Point2d &p)
{
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

}  // namespace vservo
