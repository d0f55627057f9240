// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/TrackingArguments.h"

#include "apps/CameraArguments.h"

#include <algorithm>

namespace vservo::cli {

void declare_tracking_options(CommandLine &cl)
{
  cl.value("z", "METRES", "depth assumed by the image Jacobian", "0.5")
      .within(valid::jacobian_depth_m)
      .flag("true-depth", "use each point's true depth instead of --z")
      .value("robot", "pa10|free-camera", "the PA10 carrying the camera, or a free-flying camera without limits",
             "pa10")
      .value_alias("camera", kFreeCameraOption)
      .value("limit", "scale|clamp|bounded",
             "velocity limiting: scale the whole step (direction kept), clamp joints one by one, or the "
             "least-squares step within the limits; the course's one-step law scales, so this default differs "
             "from servo's (bounded)",
             "scale")
      .value("damping", "PX_PER_RAD",
             "singular values of the image-to-joint Jacobian below this are damped (0 = pure pseudo-inverse)", "1")
      .within(valid::damping_px_per_rad)
      .value("lost-px", "PX", "tracking counts as lost when a point's error exceeds this (or it leaves the image)",
             "200")
      .within(valid::lost_error_px);
  declare_camera_options(cl, simulated_camera_help());
}

TrackingOptions tracking_options_from(const CommandLine &cl)
{
  TrackingOptions options;
  options.camera = simulated_camera_from(cl);
  options.z = cl.positive_number("z");
  options.true_depth = cl.flag_set("true-depth");
  // The tracking experiment's step per pose of up to seconds would take that long on ViSP's
  // real-time Viper simulator: its robots are the two of the course's experiment.
  options.robot = robot_from(cl, {RobotKind::pa10, RobotKind::camera});
  options.limit = parse_step_limit(cl.choice("limit", {"scale", "clamp", "bounded"}));
  options.damping = cl.number("damping");
  options.lost_px = cl.positive_number("lost-px");
  return options;
}

std::string robot_option_name(RobotKind kind)
{
  return kind == RobotKind::camera ? kFreeCameraOption : robot_kind_name(kind);
}

std::vector<std::string> robot_option_names(const std::vector<RobotKind> &robots)
{
  std::vector<std::string> names;
  for (const RobotKind robot : robots)
    names.push_back(robot_option_name(robot));
  return names;
}

RobotKind robot_from(const CommandLine &cl, const std::vector<RobotKind> &robots)
{
  const std::vector<std::string> names = robot_option_names(robots);
  const std::string name = cl.choice("robot", names);
  return robots[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())];
}

int parse_point_count(const std::string &command, const std::string &text)
{
  if (text == "1" || text == "2" || text == "3")
    return text[0] - '0';
  throw UsageError(command + ": --points must be 1, 2 or 3, got '" + text + "'");
}

}  // namespace vservo::cli
