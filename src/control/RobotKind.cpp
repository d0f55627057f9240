#include <vservo/control/RobotKind.h>

#include <stdexcept>

#include <vservo/control/FreeCamera.h>
#include <vservo/control/Pa10Robot.h>

namespace vservo {

std::vector<std::string> robot_kind_names() { return {"pa10", "camera"}; }

RobotKind parse_robot_kind(const std::string &name)
{
  if (name == "pa10")
    return RobotKind::pa10;
  if (name == "camera")
    return RobotKind::camera;
  throw std::invalid_argument("unknown robot '" + name + "'; valid: pa10, camera");
}

std::string robot_kind_name(RobotKind kind) { return kind == RobotKind::pa10 ? "pa10" : "camera"; }

std::unique_ptr<ServoRobot> make_robot(RobotKind kind, const JointVector &start_q)
{
  auto arm = std::make_unique<Pa10Robot>(start_q);
  if (kind == RobotKind::pa10)
    return arm;
  return std::make_unique<FreeCamera>(arm->camera_pose());
}

}  // namespace vservo
