// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/robot/VelocityLimit.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vservo {
namespace {

void require_joint_limits(const RobotLimits &limits)
{
  if (limits.velocity_max.size() != kPa10Joints || limits.position_min.size() != kPa10Joints ||
      limits.position_max.size() != kPa10Joints)
    throw std::invalid_argument("joint limits: " + std::to_string(kPa10Joints) + " entries each expected, got " +
                                std::to_string(limits.velocity_max.size()) + " velocity and " +
                                std::to_string(limits.position_min.size()) + " / " +
                                std::to_string(limits.position_max.size()) + " position limits");
}

}  // namespace

double velocity_ratio_max(const JointVector &dq, double dt, const RobotLimits &limits)
{
  require_joint_limits(limits);
  if (!(dt > 0))
    throw std::invalid_argument("time step dt must be > 0 s, got " + std::to_string(dt));
  double worst = 0;
  for (int i = 0; i < kPa10Joints; ++i)
    worst = std::max(worst, std::abs(dq[i]) / (dt * limits.velocity_max[i]));
  return worst;
}

double velocity_limit_scale(const JointVector &dq, double dt, const RobotLimits &limits)
{
  const double ratio = velocity_ratio_max(dq, dt, limits);
  return ratio > 1 ? 1 / ratio : 1.0;
}

LimitedStep limit_joint_step(const JointVector &q, const JointVector &dq, double dt, const RobotLimits &limits,
                             LimitMode mode)
{
  for (int i = 0; i < kPa10Joints; ++i) {
    if (!std::isfinite(dq[i]) || !std::isfinite(q[i]))
      throw std::invalid_argument("joint step or configuration is not finite at joint " + std::to_string(i + 1));
  }
  LimitedStep out;
  out.velocity_ratio_max = velocity_ratio_max(dq, dt, limits);
  out.saturated = out.velocity_ratio_max > 1;
  const double scale = out.saturated ? 1 / out.velocity_ratio_max : 1.0;
  for (int i = 0; i < kPa10Joints; ++i) {
    const double bound = dt * limits.velocity_max[i];
    double step = mode == LimitMode::scale ? dq[i] * scale : std::clamp(dq[i], -bound, bound);
    // Rounding may leave the scaled worst joint a hair above its bound.
    step = std::clamp(step, -bound, bound);
    const double target = std::clamp(q[i] + step, limits.position_min[i], limits.position_max[i]);
    if (target != q[i] + step)
      out.saturated = true;
    // A start outside the range is brought back no faster than the velocity limit allows.
    out.dq[i] = std::clamp(target - q[i], -bound, bound);
  }
  return out;
}

}  // namespace vservo

