// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/Scene.h>

#include <stdexcept>
#include <string>

#include <vservo/robot/PoseConversion.h>

namespace vservo {

vpHomogeneousMatrix marker_start_pose() { return pose_from_xyz_rpy({-0.0315, -0.819, 1.649, 0, 0, deg_to_rad(-90)}); }

vpHomogeneousMatrix background_pose()
{
  return pose_from_xyz_rpy({-0.15, -2.1, 1.5, 0, deg_to_rad(180), deg_to_rad(-90)});
}

std::vector<vpPoint> tracked_marker_points(int count)
{
  switch (count) {
  case 1:
    return {vpPoint(0, 0, 0)};
  case 2:
    return {vpPoint(0.15, 0.15, 0), vpPoint(-0.15, 0.15, 0)};
  case 3:
    return {vpPoint(0.15, 0.15, 0), vpPoint(-0.15, 0.15, 0), vpPoint(0.15, -0.15, 0)};
  default:
    throw std::invalid_argument("number of tracked points must be 1, 2 or 3, got " + std::to_string(count));
  }
}

}  // namespace vservo
