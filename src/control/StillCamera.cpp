// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/StillCamera.h>

#include <vservo/control/FreeCameraModel.h>

namespace vservo {

StillCamera::StillCamera(const vpHomogeneousMatrix &world_T_camera) : world_T_camera_(world_T_camera) {}

vpColVector StillCamera::setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration)
{
  check_camera_twist_command("still camera", frame, velocity, duration);
  return velocity;
}

RobotConfiguration StillCamera::getPosition() const { return free_camera_configuration(world_T_camera_); }

}  // namespace vservo
