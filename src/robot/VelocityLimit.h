// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Keeping joint steps within the PA10's velocity and position limits.

#include <vservo/robot/Pa10Model.h>
#include <vservo/robot/RobotLimits.h>

namespace vservo {

/// scale: the whole step is shrunk so the worst joint sits exactly at its velocity limit
/// (the direction in joint space is kept). clamp: each joint is clipped on its own.
enum class LimitMode { scale, clamp };

struct LimitedStep {
  JointVector dq{};
  /// max_i |dq_i| / (dt * qd_max_i) of the step as requested (> 1 means it had to be limited).
  double velocity_ratio_max = 0;
  bool saturated = false;
};

/// `limits` are the PA10's (kPa10Joints entries each, as Pa10Model::limits); the functions
/// throw std::invalid_argument for limits of another size.

/// max_i |dq_i| / (dt * velocity_max_i); dt must be > 0.
double velocity_ratio_max(const JointVector &dq, double dt, const RobotLimits &limits);

/// The factor (<= 1) by which `dq` must be scaled to respect the velocity limits over dt.
double velocity_limit_scale(const JointVector &dq, double dt, const RobotLimits &limits);

/// Applies the velocity limits over `dt`, then shortens joints that would leave their
/// position range from `q` (they stop at the limit).
LimitedStep limit_joint_step(const JointVector &q, const JointVector &dq, double dt, const RobotLimits &limits,
                             LimitMode mode);

}  // namespace vservo
