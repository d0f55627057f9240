// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Any ViSP vpRobot as a RobotActuator, controlled in joint velocity: vpRobotViper850,
// vpRobotAfma6, vpRobotFranka, ... or ViSP's simulators of them. The robot is not owned.

#include <functional>

#include <visp3/robot/vpRobot.h>

#include <vservo/control/RobotActuator.h>

namespace vservo {

class VpRobotActuator final : public RobotActuator {
public:
  /// How a command's duration passes. `before(duration)` runs ahead of vpRobot::setVelocity,
  /// `after(duration)` returns once the robot has moved for `duration` seconds.
  struct Timing {
    std::function<void(double)> before;
    std::function<void(double)> after;
  };
  /// A real robot: the command acts in real time; `after` sleeps for the duration and the
  /// velocity stays commanded until the next one.
  static Timing real_time();

  /// Puts `robot` in vpRobot::STATE_VELOCITY_CONTROL.
  VpRobotActuator(vpRobot &robot, Timing timing = real_time());

  /// `frame`: vpRobot::JOINT_STATE. Returns the joint velocity executed: the joints' motion
  /// over `duration` as getPosition reports it.
  vpColVector setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration) override;
  /// vpRobot::getPosition(vpRobot::JOINT_STATE).
  RobotConfiguration getPosition() const override;

private:
  vpRobot *robot_;
  Timing timing_;
};

}  // namespace vservo
