#include <vservo/control/RobotKind.h>

#include <vservo/control/FreeCamera.h>
#include <vservo/control/Pa10Robot.h>
#include <vservo/core/NameTable.h>

namespace vservo {

namespace {

constexpr NameTable<RobotKind, 2> kRobotKindNames{{{RobotKind::pa10, "pa10"}, {RobotKind::camera, "camera"}}};

}  // namespace

std::vector<std::string> robot_kind_names() { return kRobotKindNames.names(); }

RobotKind parse_robot_kind(const std::string &name) { return kRobotKindNames.parse(name, "robot"); }

std::string robot_kind_name(RobotKind kind) { return kRobotKindNames.name_of(kind); }

std::unique_ptr<ServoRobot> make_robot(RobotKind kind, const JointVector &start_q)
{
  auto arm = std::make_unique<Pa10Robot>(start_q);
  if (kind == RobotKind::pa10)
    return arm;
  return std::make_unique<FreeCamera>(arm->camera_pose());
}

}  // namespace vservo
