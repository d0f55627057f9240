// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The PA10 with its camera as a RobotModel: the project's DH model (robot/Pa10Model), joint
// velocities, the course's velocity and position limits.

#include <vservo/control/RobotModel.h>
#include <vservo/robot/Pa10Model.h>

namespace vservo {

class Pa10KinematicModel final : public RobotModel {
public:
  Pa10KinematicModel();

  vpServo::vpServoType servo_type() const override { return vpServo::EYEINHAND_L_cVe_eJe; }
  vpRobot::vpControlFrameType velocity_frame() const override { return vpRobot::JOINT_STATE; }
  unsigned int dof() const override { return kPa10Joints; }
  const RobotLimits &limits() const override { return model_.limits; }
  /// Forward kinematics and the tool Jacobian of the configuration's 7 joints.
  RobotState state_at(const RobotConfiguration &configuration) const override;
  /// The joint step velocity x duration within the limits (robot/VelocityLimit, LimitMode::scale).
  RobotMotion moved(const RobotConfiguration &from, const vpColVector &velocity, double duration) const override;
  vpColVector velocity_between(const RobotConfiguration &from, const RobotConfiguration &to,
                               double duration) const override;

  const Pa10Model &model() const { return model_; }

private:
  Pa10Model model_;
  vpVelocityTwistMatrix cVe_;
};

/// The configuration of the PA10 at joint angles `q`.
RobotConfiguration pa10_configuration(const JointVector &q);

}  // namespace vservo
