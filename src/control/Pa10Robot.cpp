#include <vservo/control/Pa10Robot.h>

#include <stdexcept>
#include <string>

#include <vservo/robot/VelocityLimit.h>

namespace vservo {
Pa10Robot::Pa10Robot(const JointVector &q)
    : model_(make_pa10_model()), cVe_(model_.tool_T_camera.inverse()), q_(q)
{
  compute_kinematics();
}

void Pa10Robot::compute_kinematics()
{
  frames_ = forward_kinematics(model_, q_);
  eJe_ = tool_jacobian_tool(frames_);
  ++kinematics_updates_;
}

std::unique_ptr<ServoRobot> Pa10Robot::clone() const { return std::make_unique<Pa10Robot>(*this); }

vpHomogeneousMatrix Pa10Robot::camera_pose() const { return model_.world_T_base * frames_.base_T_camera; }

vpHomogeneousMatrix Pa10Robot::end_effector_pose() const { return model_.world_T_base * frames_.base_T_tool; }

vpColVector Pa10Robot::positions() const
{
  vpColVector q(kPa10Joints);
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    q[i] = q_[i];
  return q;
}

vpColVector Pa10Robot::set_velocity(const vpColVector &velocity, double duration)
{
  if (velocity.size() != kPa10Joints)
    throw std::invalid_argument("PA10: " + std::to_string(velocity.size()) + " joint velocities for " +
                                std::to_string(kPa10Joints) + " joints");
  if (!(duration > 0))
    throw std::invalid_argument("PA10: a velocity needs a duration > 0 s, got " + std::to_string(duration));
  JointVector dq{};
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    dq[i] = velocity[i] * duration;
  const LimitedStep step = limit_joint_step(q_, dq, duration, model_.limits, LimitMode::scale);
  vpColVector executed(kPa10Joints);
  for (unsigned int i = 0; i < kPa10Joints; ++i) {
    q_[i] += step.dq[i];
    executed[i] = step.dq[i] / duration;
  }
  compute_kinematics();
  return executed;
}

vpColVector Pa10Robot::velocity_to(const ServoRobot &other, double duration) const
{
  const vpColVector target = other.positions();
  if (target.size() != kPa10Joints)
    throw std::invalid_argument("PA10: the velocity to a robot without 7 joints is undefined");
  return (target - positions()) / duration;
}

}  // namespace vservo
