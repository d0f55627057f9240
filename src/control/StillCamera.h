// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The camera of a dry run (`vservo servo --robot none`): no robot carries it, so nothing moves.
// It takes the camera twists the task commands, reports each as executed (the loop logs and
// shows what a robot would have been asked for) and stays where it is. Its model is
// FreeCameraModel (vpServo::EYEINHAND_CAMERA, no joints, no limits).

#include <vservo/control/RobotActuator.h>

namespace vservo {

class StillCamera final : public RobotActuator {
public:
  explicit StillCamera(const vpHomogeneousMatrix &world_T_camera);

  /// Checks the command as FreeCamera does (`frame` vpRobot::CAMERA_FRAME, a 6-component
  /// twist, duration > 0) and returns it; the camera does not move.
  vpColVector setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration) override;
  /// The pose it was made at, always.
  RobotConfiguration getPosition() const override;

private:
  vpHomogeneousMatrix world_T_camera_;
};

}  // namespace vservo
