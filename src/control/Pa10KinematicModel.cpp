// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/Pa10KinematicModel.h>

#include <stdexcept>
#include <string>

#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/VelocityLimit.h>

namespace vservo {
namespace {

JointVector joints_of(const RobotConfiguration &configuration)
{
  if (configuration.joints.size() != kPa10Joints)
    throw std::invalid_argument("PA10: a configuration has " + std::to_string(kPa10Joints) + " joint positions, got " +
                                std::to_string(configuration.joints.size()));
  JointVector q{};
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    q[i] = configuration.joints[i];
  return q;
}

}  // namespace

Pa10KinematicModel::Pa10KinematicModel() : model_(make_pa10_model()), cVe_(model_.tool_T_camera.inverse()) {}

RobotState Pa10KinematicModel::state_at(const RobotConfiguration &configuration) const
{
  const Pa10Frames frames = forward_kinematics(model_, joints_of(configuration));
  RobotState state;
  state.configuration = configuration;
  state.world_T_camera = model_.world_T_base * frames.base_T_camera;
  state.world_T_end_effector = model_.world_T_base * frames.base_T_tool;
  state.cVe = cVe_;
  state.eJe = tool_jacobian_tool(frames);
  return state;
}

RobotMotion Pa10KinematicModel::moved(const RobotConfiguration &from, const vpColVector &velocity, double duration) const
{
  if (velocity.size() != kPa10Joints)
    throw std::invalid_argument("PA10: " + std::to_string(velocity.size()) + " joint velocities for " +
                                std::to_string(kPa10Joints) + " joints");
  if (!(duration > 0))
    throw std::invalid_argument("PA10: a velocity needs a duration > 0 s, got " + std::to_string(duration));
  JointVector dq{};
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    dq[i] = velocity[i] * duration;
  const LimitedStep step = limit_joint_step(joints_of(from), dq, duration, model_.limits, LimitMode::scale);
  RobotMotion motion{from, vpColVector(kPa10Joints)};
  for (unsigned int i = 0; i < kPa10Joints; ++i) {
    motion.to.joints[i] += step.dq[i];
    motion.executed[i] = step.dq[i] / duration;
  }
  return motion;
}

vpColVector Pa10KinematicModel::velocity_between(const RobotConfiguration &from, const RobotConfiguration &to,
                                                 double duration) const
{
  joints_of(from);
  joints_of(to);
  return (to.joints - from.joints) / duration;
}

RobotConfiguration pa10_configuration(const JointVector &q)
{
  RobotConfiguration configuration;
  configuration.joints.resize(kPa10Joints);
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    configuration.joints[i] = q[i];
  return configuration;
}

}  // namespace vservo
