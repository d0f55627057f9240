// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A free-flying camera as a RobotModel: its configuration is its pose, it takes its own twist
// (vpServo::EYEINHAND_CAMERA) and has no joints and no limits.

#include <string>

#include <vservo/control/RobotModel.h>

namespace vservo {

class FreeCameraModel final : public RobotModel {
public:
  FreeCameraModel();

  vpServo::vpServoType servo_type() const override { return vpServo::EYEINHAND_CAMERA; }
  vpRobot::vpControlFrameType velocity_frame() const override { return vpRobot::CAMERA_FRAME; }
  unsigned int dof() const override { return 6; }
  const RobotLimits &limits() const override { return limits_; }
  RobotState state_at(const RobotConfiguration &configuration) const override;
  /// The pose times the exponential map of the twist, as vpSimulatorCamera integrates it.
  RobotMotion moved(const RobotConfiguration &from, const vpColVector &velocity, double duration) const override;
  vpColVector velocity_between(const RobotConfiguration &from, const RobotConfiguration &to,
                               double duration) const override;

private:
  RobotLimits limits_;
};

/// The configuration of a free camera at `world_T_camera`.
RobotConfiguration free_camera_configuration(const vpHomogeneousMatrix &world_T_camera);

/// Refuses, naming `actuator`, a command a camera cannot take: `frame` not
/// vpRobot::CAMERA_FRAME, a velocity of other than 6 components, a duration not > 0.
void check_camera_twist_command(const std::string &actuator, vpRobot::vpControlFrameType frame,
                                const vpColVector &velocity, double duration);

}  // namespace vservo
