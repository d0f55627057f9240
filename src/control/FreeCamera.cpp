// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/FreeCamera.h>

#include <limits>

#include <vservo/control/FreeCameraModel.h>

namespace vservo {

FreeCamera::FreeCamera(const vpHomogeneousMatrix &world_T_camera)
{
  // vpSimulatorCamera saturates at 1 m/s and 90 deg/s by default; this camera has no limits.
  camera_.setMaxTranslationVelocity(std::numeric_limits<double>::max());
  camera_.setMaxRotationVelocity(std::numeric_limits<double>::max());
  camera_.setPosition(world_T_camera);
}

vpColVector FreeCamera::setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration)
{
  check_camera_twist_command("free camera", frame, velocity, duration);
  camera_.setSamplingTime(duration);
  camera_.setVelocity(vpRobot::CAMERA_FRAME, velocity);
  return velocity;
}

RobotConfiguration FreeCamera::getPosition() const { return free_camera_configuration(camera_.getPosition()); }

}  // namespace vservo
