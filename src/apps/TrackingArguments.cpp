#include "apps/TrackingArguments.h"

#include "apps/CameraArguments.h"

namespace vservo::cli {

void declare_tracking_options(CommandLine &cl)
{
  cl.value("z", "METRES", "depth assumed by the image Jacobian", "0.5")
      .within(valid::jacobian_depth_m)
      .flag("true-depth", "use each point's true depth instead of --z")
      .value("robot", "pa10|camera", "the PA10 carrying the camera, or a free-flying camera without limits", "pa10")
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
  options.robot = parse_robot_kind(
      cl.choice("robot", {robot_kind_name(RobotKind::pa10), robot_kind_name(RobotKind::camera)}));
  options.limit = parse_step_limit(cl.choice("limit", {"scale", "clamp", "bounded"}));
  options.damping = cl.number("damping");
  options.lost_px = cl.positive_number("lost-px");
  return options;
}

int parse_point_count(const std::string &command, const std::string &text)
{
  if (text == "1" || text == "2" || text == "3")
    return text[0] - '0';
  throw UsageError(command + ": --points must be 1, 2 or 3, got '" + text + "'");
}

}  // namespace vservo::cli
