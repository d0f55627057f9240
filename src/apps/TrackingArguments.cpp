#include "apps/TrackingArguments.h"

namespace vservo::cli {

void declare_tracking_options(CommandLine &cl)
{
  cl.value("z", "METRES", "depth assumed by the image Jacobian", "0.5")
      .within(valid::jacobian_depth_m)
      .flag("true-depth", "use each point's true depth instead of --z")
      .value("limit", "scale|clamp",
             "velocity limiting: scale the whole step (direction kept) or clamp joints one by one", "scale")
      .value("damping", "PX_PER_RAD",
             "singular values of the image-to-joint Jacobian below this are damped (0 = pure pseudo-inverse)", "1")
      .within(valid::damping_px_per_rad)
      .value("lost-px", "PX", "tracking counts as lost when a point's error exceeds this (or it leaves the image)",
             "200")
      .within(valid::lost_error_px);
}

TrackingOptions tracking_options_from(const CommandLine &cl)
{
  TrackingOptions options;
  options.z = cl.positive_number("z");
  options.true_depth = cl.flag_set("true-depth");
  options.limit = cl.choice("limit", {"scale", "clamp"}) == "scale" ? LimitMode::scale : LimitMode::clamp;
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
