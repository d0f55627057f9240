// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/RobotKind.h>

#include <memory>

#include <vservo/control/FreeCamera.h>
#include <vservo/control/FreeCameraModel.h>
#include <vservo/control/Pa10KinematicModel.h>
#include <vservo/control/SimulatedRobot.h>
#include <vservo/control/Afma6Robot.h>
#include <vservo/control/StillCamera.h>
#include <vservo/control/Viper850Robot.h>
#include <vservo/core/NameTable.h>

namespace vservo {

namespace {

constexpr NameTable<RobotKind, 5> kRobotKindNames{{{RobotKind::pa10, "pa10"},
                                                   {RobotKind::camera, "camera"},
                                                   {RobotKind::viper850, "viper850"},
                                                   {RobotKind::afma6, "afma6"},
                                                   {RobotKind::none, "none"}}};

}  // namespace

std::vector<std::string> robot_kind_names() { return kRobotKindNames.names(); }

RobotKind parse_robot_kind(const std::string &name) { return kRobotKindNames.parse(name, "robot"); }

std::string robot_kind_name(RobotKind kind) { return kRobotKindNames.name_of(kind); }

ServoRobot make_robot(RobotKind kind, const JointVector &start_q)
{
  const auto arm = std::make_shared<const Pa10KinematicModel>();
  const RobotConfiguration arm_start = pa10_configuration(start_q);
  if (kind == RobotKind::pa10)
    return {arm, std::make_unique<SimulatedRobot>(arm, arm_start)};
  const vpHomogeneousMatrix world_T_camera = arm->state_at(arm_start).world_T_camera;
  if (kind == RobotKind::viper850)
    return make_viper850_robot(world_T_camera);
  if (kind == RobotKind::afma6)
    return make_afma6_robot(world_T_camera);
  if (kind == RobotKind::none)
    return {std::make_shared<const FreeCameraModel>(), std::make_unique<StillCamera>(world_T_camera)};
  return {std::make_shared<const FreeCameraModel>(), std::make_unique<FreeCamera>(world_T_camera)};
}

}  // namespace vservo
