// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/robot/RobotLimits.h>

#include <algorithm>
#include <cmath>

namespace vservo {

double velocity_limit_ratio(const vpColVector &velocity, const RobotLimits &limits)
{
  double worst = 0;
  for (unsigned int i = 0; i < velocity.size(); ++i)
    worst = std::max(worst, std::abs(velocity[i]) / limits.velocity_max[i]);
  return worst;
}

}  // namespace vservo
