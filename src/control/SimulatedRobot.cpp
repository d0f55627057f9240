// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/SimulatedRobot.h>

#include <stdexcept>
#include <utility>

namespace vservo {

SimulatedRobot::SimulatedRobot(std::shared_ptr<const RobotModel> model, const RobotConfiguration &start)
    : model_(std::move(model)), configuration_(start)
{
  if (!model_)
    throw std::invalid_argument("simulated robot: no kinematic model");
  model_->state_at(configuration_);  // refuses a configuration the model does not have
}

vpColVector SimulatedRobot::setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration)
{
  if (frame != model_->velocity_frame())
    throw std::invalid_argument("simulated robot: velocities are given in its model's velocity frame");
  RobotMotion motion = model_->moved(configuration_, velocity, duration);
  configuration_ = std::move(motion.to);
  return motion.executed;
}

}  // namespace vservo
