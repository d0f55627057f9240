// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/JointLimitAvoidance.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vservo {

vpColVector joint_limit_avoidance(const vpMatrix &task_jacobian, const vpColVector &q, const RobotLimits &limits,
                                  const JointLimitAvoidanceOptions &options)
{
  const unsigned int n = task_jacobian.getCols();
  if (q.size() != n || limits.position_min.size() != n || limits.position_max.size() != n)
    throw std::invalid_argument("joint-limit avoidance: joint count of q, limits and task Jacobian disagree");
  if (!(options.zone >= 0 && options.zone < 0.5) || !(options.gain >= 0))
    throw std::invalid_argument("joint-limit avoidance: zone must be in [0, 0.5) and gain >= 0");
  vpColVector pull(n, 0.0);
  bool any = false;
  for (unsigned int i = 0; i < n; ++i) {
    const double range = limits.position_max[i] - limits.position_min[i];
    if (!std::isfinite(range))
      continue;
    const double low_edge = limits.position_min[i] + options.zone * range;
    const double high_edge = limits.position_max[i] - options.zone * range;
    if (q[i] < low_edge)
      pull[i] = options.gain * (low_edge - q[i]);
    else if (q[i] > high_edge)
      pull[i] = options.gain * (high_edge - q[i]);
    any = any || pull[i] != 0;
  }
  if (!any)
    return pull;
  vpMatrix null_projector;
  null_projector.eye(n);
  null_projector -= task_jacobian.pseudoInverse() * task_jacobian;
  return null_projector * pull;
}

double joint_limit_margin(const vpColVector &q, const RobotLimits &limits, int &joint)
{
  double smallest = 0.5;
  joint = 0;
  for (unsigned int i = 0; i < q.size(); ++i) {
    const double range = limits.position_max[i] - limits.position_min[i];
    const double margin = std::min(q[i] - limits.position_min[i], limits.position_max[i] - q[i]) / range;
    if (margin < smallest) {
      smallest = margin;
      joint = static_cast<int>(i) + 1;
    }
  }
  return smallest;
}

}  // namespace vservo
