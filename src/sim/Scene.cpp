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

bool project_to_pixel(const vpCameraParameters &camera, const vpColVector &point_in_camera, double &u, double &v)
{
  const double z = point_in_camera[2];
  if (!(z > 1e-9))
    return false;
  u = camera.get_u0() + camera.get_px() * point_in_camera[0] / z;
  v = camera.get_v0() + camera.get_py() * point_in_camera[1] / z;
  return true;
}

}  // namespace vservo
