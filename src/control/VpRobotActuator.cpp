// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/VpRobotActuator.h>

#include <stdexcept>
#include <string>
#include <utility>

#include <visp3/core/vpTime.h>

namespace vservo {

VpRobotActuator::Timing VpRobotActuator::real_time()
{
  return {[](double) {}, [](double duration) { vpTime::wait(1e3 * duration); }};
}

VpRobotActuator::VpRobotActuator(vpRobot &robot, Timing timing) : robot_(&robot), timing_(std::move(timing))
{
  if (!timing_.before || !timing_.after)
    throw std::invalid_argument("vpRobot actuator: the timing needs both its before and after steps");
  robot_->setRobotState(vpRobot::STATE_VELOCITY_CONTROL);
}

vpColVector VpRobotActuator::setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration)
{
  if (frame != vpRobot::JOINT_STATE)
    throw std::invalid_argument("vpRobot actuator: velocities are joint velocities (vpRobot::JOINT_STATE)");
  if (!(duration > 0))
    throw std::invalid_argument("vpRobot actuator: a velocity needs a duration > 0 s, got " + std::to_string(duration));
  const vpColVector before = getPosition().joints;
  if (velocity.size() != before.size())
    throw std::invalid_argument("vpRobot actuator: " + std::to_string(velocity.size()) + " joint velocities for " +
                                std::to_string(before.size()) + " joints");
  timing_.before(duration);
  robot_->setVelocity(vpRobot::JOINT_STATE, velocity);
  timing_.after(duration);
  return (getPosition().joints - before) / duration;
}

RobotConfiguration VpRobotActuator::getPosition() const
{
  RobotConfiguration configuration;
  robot_->getPosition(vpRobot::JOINT_STATE, configuration.joints);
  return configuration;
}

}  // namespace vservo
