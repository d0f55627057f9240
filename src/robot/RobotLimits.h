// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The limits of a robot, per degree of freedom: the PA10's joints (Pa10Model) and any robot a
// servo loop drives (control/ServoRobot.h) use this one description.

#include <visp3/core/vpColVector.h>

namespace vservo {

/// One entry per degree of freedom, all three of the same size.
struct RobotLimits {
  vpColVector velocity_max;  ///< > 0 each (rad/s for a joint); +infinity when unbounded
  vpColVector position_min;  ///< rad for a joint; -infinity when unbounded
  vpColVector position_max;  ///< rad for a joint; +infinity when unbounded
};

/// max_i |velocity_i| / velocity_max_i (0 for unbounded degrees of freedom).
double velocity_limit_ratio(const vpColVector &velocity, const RobotLimits &limits);

}  // namespace vservo
