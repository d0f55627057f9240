// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// How the servo step shares a motion among the joints (`--joint-weights`).

#include <string>
#include <vector>

#include <vservo/robot/RobotLimits.h>

namespace vservo {

/// The step has the least sum (qd_i / w_i)^2. equal: w_i = 1. velocity: w_i = qd_max_i / qd_min
/// (by how fast each joint can move). sqrt_velocity: the square root of that.
enum class JointWeights { equal, sqrt_velocity, velocity };

std::vector<std::string> joint_weights_names();  ///< "velocity", "sqrt-velocity", "equal"
JointWeights parse_joint_weights(const std::string &name);

/// The weights w_i of `weights` for a robot with `limits`, as ServoStepOptions::weights takes
/// them: empty for equal, and for a robot with an unbounded velocity (all 1).
std::vector<double> joint_weight_values(JointWeights weights, const RobotLimits &limits);

}  // namespace vservo
