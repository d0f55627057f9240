// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/JointWeights.h>

#include <stdexcept>

#include <vservo/control/ServoController.h>
#include <vservo/core/NameTable.h>

namespace vservo {
namespace {

constexpr NameTable<JointWeights, 3> kJointWeightsNames{{{JointWeights::velocity, "velocity"},
                                                         {JointWeights::sqrt_velocity, "sqrt-velocity"},
                                                         {JointWeights::equal, "equal"}}};

}  // namespace

std::vector<std::string> joint_weights_names() { return kJointWeightsNames.names(); }

JointWeights parse_joint_weights(const std::string &name) { return kJointWeightsNames.parse(name, "joint weights"); }

std::vector<double> joint_weight_values(JointWeights weights, const RobotLimits &limits)
{
  switch (weights) {
  case JointWeights::equal:
    return {};
  case JointWeights::sqrt_velocity:
    return velocity_limit_weights(limits, 0.5).toStdVector();
  case JointWeights::velocity:
    return velocity_limit_weights(limits, 1.0).toStdVector();
  }
  throw std::logic_error("unhandled joint weights");
}

}  // namespace vservo
