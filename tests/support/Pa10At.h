// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The PA10's kinematic model at one configuration, for tests that plan servo steps on it.

#include <vservo/control/Pa10KinematicModel.h>
#include <vservo/robot/Pa10Model.h>

namespace vservo {

struct Pa10At {
  explicit Pa10At(const JointVector &joints = pa10_start_configuration())
      : q(joints), state(model.state_at(pa10_configuration(joints)))
  {
  }

  vpHomogeneousMatrix camera_pose() const { return state.world_T_camera; }
  vpServo::vpServoType servo_type() const { return model.servo_type(); }
  const RobotLimits &limits() const { return model.limits(); }

  Pa10KinematicModel model;
  JointVector q;
  RobotState state;
};

}  // namespace vservo
