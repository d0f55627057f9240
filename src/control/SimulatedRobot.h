// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A simulated robot that moves exactly as its kinematic model says (the PA10 of the project's
// simulation): an actuator whose motion is RobotModel::moved.

#include <memory>

#include <vservo/control/RobotActuator.h>

namespace vservo {

class SimulatedRobot final : public RobotActuator {
public:
  SimulatedRobot(std::shared_ptr<const RobotModel> model, const RobotConfiguration &start);

  vpColVector setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration) override;
  RobotConfiguration getPosition() const override { return configuration_; }

private:
  std::shared_ptr<const RobotModel> model_;
  RobotConfiguration configuration_;
};

}  // namespace vservo
