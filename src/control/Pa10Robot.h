#pragma once
// The PA10 with its camera as a ServoRobot: joint-velocity control of the project's DH model.
// Compute, then get (as pinocchio's forwardKinematics / getJointJacobian): the kinematic state
// (the frames of forward_kinematics and the tool Jacobian) is computed once after each joint
// update; the pose and Jacobian queries read it.

#include <cstddef>

#include <vservo/control/ServoRobot.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>

namespace vservo {

class Pa10Robot final : public ServoRobot {
public:
  explicit Pa10Robot(const JointVector &q = pa10_start_configuration());

  std::unique_ptr<ServoRobot> clone() const override;
  vpServo::vpServoType servo_type() const override { return vpServo::EYEINHAND_L_cVe_eJe; }
  unsigned int dof() const override { return kPa10Joints; }
  vpHomogeneousMatrix camera_pose() const override;
  vpHomogeneousMatrix end_effector_pose() const override;
  vpVelocityTwistMatrix cVe() const override { return cVe_; }
  vpMatrix eJe() const override { return eJe_; }
  const RobotLimits &limits() const override { return model_.limits; }
  vpColVector positions() const override;
  vpColVector set_velocity(const vpColVector &velocity, double duration) override;
  vpColVector velocity_to(const ServoRobot &other, double duration) const override;

  const JointVector &q() const { return q_; }
  const Pa10Model &model() const { return model_; }
  /// Forward kinematics of the current q, computed once per change of q.
  const Pa10Frames &frames() const { return frames_; }
  /// How many times this robot (and the robot it was cloned from, before the copy) computed
  /// its kinematic state: once at construction and once per set_velocity.
  std::size_t kinematics_updates() const { return kinematics_updates_; }

private:
  void compute_kinematics();

  Pa10Model model_;
  vpVelocityTwistMatrix cVe_;
  JointVector q_{};
  Pa10Frames frames_;
  vpMatrix eJe_;
  std::size_t kinematics_updates_ = 0;
};

}  // namespace vservo
