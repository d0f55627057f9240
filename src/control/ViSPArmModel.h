// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A ViSP robot's own kinematic model as a RobotModel: vpViper850, vpViper650 or vpAfma6 (any
// class with their get_fMc, get_fMe, get_cVe, get_eJe and getJointMin/Max), placed in the
// world by the pose of its reference frame, with the joint velocity limits vpRobot saturates at.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <vservo/control/RobotModel.h>

namespace vservo {

template <class Kinematics>
class ViSPArmModel final : public RobotModel {
public:
  /// `max_joint_velocity`: rad/s, the vpRobot's getMaxRotationVelocity() for an arm whose joints
  /// all turn (vpRobot scales a joint velocity above it down as a whole). `position_margin` (rad)
  /// is kept free at both ends of each joint's range: ViSP's simulators stop the whole arm when a
  /// joint reaches its limit, even exactly.
  ViSPArmModel(const Kinematics &kinematics, const vpHomogeneousMatrix &world_T_reference, double max_joint_velocity,
               double position_margin = 0)
      : ViSPArmModel(kinematics, world_T_reference,
                     vpColVector(kinematics.getJointMin().size(), max_joint_velocity), position_margin)
  {
  }

  /// One velocity limit per joint, in the joint's unit per second: a gantry such as the Afma6 has
  /// getMaxTranslationVelocity() (m/s) on its prismatic joints and getMaxRotationVelocity() on
  /// the others. `position_margin` is in each joint's unit.
  ViSPArmModel(const Kinematics &kinematics, const vpHomogeneousMatrix &world_T_reference,
               const vpColVector &max_joint_velocities, double position_margin = 0)
      : kinematics_(kinematics), world_T_reference_(world_T_reference)
  {
    const unsigned int joints = kinematics_.getJointMin().size();
    if (max_joint_velocities.size() != joints)
      throw std::invalid_argument("ViSP arm: " + std::to_string(max_joint_velocities.size()) +
                                  " joint velocity limits for " + std::to_string(joints) + " joints");
    for (unsigned int i = 0; i < joints; ++i)
      if (!(max_joint_velocities[i] > 0))
        throw std::invalid_argument("ViSP arm: every joint velocity limit must be > 0");
    if (!(position_margin >= 0))
      throw std::invalid_argument("ViSP arm: the position margin must be >= 0");
    kinematics_.get_cVe(cVe_);
    limits_.position_min = kinematics_.getJointMin() + vpColVector(joints, position_margin);
    limits_.position_max = kinematics_.getJointMax() - vpColVector(joints, position_margin);
    limits_.velocity_max = max_joint_velocities;
  }

  vpServo::vpServoType servo_type() const override { return vpServo::EYEINHAND_L_cVe_eJe; }
  vpRobot::vpControlFrameType velocity_frame() const override { return vpRobot::JOINT_STATE; }
  unsigned int dof() const override { return limits_.position_min.size(); }
  const RobotLimits &limits() const override { return limits_; }

  RobotState state_at(const RobotConfiguration &configuration) const override
  {
    check(configuration);
    RobotState state;
    state.configuration = configuration;
    state.world_T_camera = world_T_reference_ * kinematics_.get_fMc(configuration.joints);
    vpHomogeneousMatrix fMe;
    kinematics_.get_fMe(configuration.joints, fMe);
    state.world_T_end_effector = world_T_reference_ * fMe;
    state.cVe = cVe_;
    kinematics_.get_eJe(configuration.joints, state.eJe);
    return state;
  }

  /// As ViSP's simulated arms move: the velocity scaled down as a whole to the limit, then the
  /// whole step cut where the first joint reaches its position limit.
  RobotMotion moved(const RobotConfiguration &from, const vpColVector &velocity, double duration) const override
  {
    check(from);
    if (velocity.size() != dof())
      throw std::invalid_argument("ViSP arm: " + std::to_string(velocity.size()) + " joint velocities for " +
                                  std::to_string(dof()) + " joints");
    if (!(duration > 0))
      throw std::invalid_argument("ViSP arm: a velocity needs a duration > 0 s, got " + std::to_string(duration));
    double scale = 1;
    for (unsigned int i = 0; i < dof(); ++i)
      if (std::abs(velocity[i]) > limits_.velocity_max[i])
        scale = std::min(scale, limits_.velocity_max[i] / std::abs(velocity[i]));
    const vpColVector step = velocity * (scale * duration);
    double fraction = 1;
    for (unsigned int i = 0; i < dof(); ++i) {
      const double q = from.joints[i] + step[i];
      if (q > limits_.position_max[i])
        fraction = std::min(fraction, std::max(0.0, (limits_.position_max[i] - from.joints[i]) / step[i]));
      else if (q < limits_.position_min[i])
        fraction = std::min(fraction, std::max(0.0, (limits_.position_min[i] - from.joints[i]) / step[i]));
    }
    RobotMotion motion{from, step * (fraction / duration)};
    motion.to.joints += step * fraction;
    return motion;
  }

  vpColVector velocity_between(const RobotConfiguration &from, const RobotConfiguration &to,
                               double duration) const override
  {
    check(from);
    check(to);
    return (to.joints - from.joints) / duration;
  }

private:
  void check(const RobotConfiguration &configuration) const
  {
    if (configuration.joints.size() != dof())
      throw std::invalid_argument("ViSP arm: a configuration has " + std::to_string(dof()) + " joint positions, got " +
                                  std::to_string(configuration.joints.size()));
  }

  Kinematics kinematics_;
  vpHomogeneousMatrix world_T_reference_;
  vpVelocityTwistMatrix cVe_;
  RobotLimits limits_;
};

}  // namespace vservo
