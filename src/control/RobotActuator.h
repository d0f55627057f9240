// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The robot that moves, in ViSP's vpRobot vocabulary: it takes a velocity and reports where it
// is. It can be neither copied nor compared; the steps are planned on its RobotModel.

#include <visp3/core/vpColVector.h>
#include <visp3/robot/vpRobot.h>

#include <vservo/control/RobotModel.h>

namespace vservo {

class RobotActuator {
public:
  virtual ~RobotActuator() = default;

  /// vpRobot::setVelocity: applies `velocity`, given in `frame` (the model's velocity_frame),
  /// for `duration` seconds, then holds still. A request beyond a velocity limit is scaled down
  /// as a whole (vpRobot's saturation); a joint stops at its position limit. Returns the
  /// velocity executed.
  virtual vpColVector setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration) = 0;

  /// vpRobot::getPosition: the joint positions of an arm, the pose of a free camera.
  virtual RobotConfiguration getPosition() const = 0;
};

}  // namespace vservo
