// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// What a visual-servoing loop drives: the actuator that moves and the kinematic model of it
// that the steps are planned on. The loop and the controller never know which robot it is.

#include <memory>

#include <vservo/control/RobotActuator.h>
#include <vservo/control/RobotModel.h>

namespace vservo {

struct ServoRobot {
  std::shared_ptr<const RobotModel> model;
  std::unique_ptr<RobotActuator> actuator;

  /// The model's kinematic state where the actuator reports the robot is.
  RobotState state() const { return model->state_at(actuator->getPosition()); }

  /// Commands `velocity` (in the model's velocity frame) for `duration` s; returns what was executed.
  vpColVector move(const vpColVector &velocity, double duration)
  {
    return actuator->setVelocity(model->velocity_frame(), velocity, duration);
  }
};

}  // namespace vservo
