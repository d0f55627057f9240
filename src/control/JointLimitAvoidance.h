// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Joint-limit avoidance as a secondary task in activation zones: a joint feels nothing until it
// comes within `zone` of its range's end, then it is pulled back toward the zone's edge, in the
// null space of the primary task so the image features do not feel it (to first order).
//
// What ViSP 3.5 lacks: vpServo::secondaryTaskJointLimitAvoidance activates only when the ratio
// of a joint's speed to a projector entry is below 1, a test whose outcome depends on the unit
// of time; at this loop's joint speeds (~1 rad/s over 50 ms steps) it would mostly stay off.

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>

#include <vservo/robot/RobotLimits.h>

namespace vservo {

struct JointLimitAvoidanceOptions {
  double zone = 0.1;  ///< activation zone at each end, as a fraction of the joint's range (0..0.5)
  double gain = 1.0;  ///< 1/s: a joint d rad deep in its zone is asked to move back at gain * d rad/s
};

/// Joint velocities (rad/s) in the null space of `task_jacobian` (m x n) that pull the joints
/// at `q` lying in an activation zone back toward its edge; zero when none is in a zone, or
/// when the task leaves no null space. Unbounded joints (infinite limits) are never in a zone.
vpColVector joint_limit_avoidance(const vpMatrix &task_jacobian, const vpColVector &q, const RobotLimits &limits,
                                  const JointLimitAvoidanceOptions &options);

/// How far `q` is from the joint limits: min_i of q_i's distance to its nearer limit over the
/// joint's range (0..0.5; 0.5 when no joint is closer, or there are none), and in `joint` that
/// joint i as 1..n (0 when none is below 0.5).
double joint_limit_margin(const vpColVector &q, const RobotLimits &limits, int &joint);

}  // namespace vservo
