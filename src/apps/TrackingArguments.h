#pragma once
// The options `vservo track` and `vservo sweep` share.

#include <vservo/io/CommandLine.h>
#include <vservo/loop/TrackingExperiment.h>

namespace vservo::cli {

/// Declares --z, --true-depth, --robot, --limit, --damping, --lost-px, --camera-params and --camera-name.
void declare_tracking_options(CommandLine &cl);

/// Reads them back (dt and points are set by the caller).
TrackingOptions tracking_options_from(const CommandLine &cl);

/// "1", "2" or "3" -> the count; anything else is a UsageError naming `command`.
int parse_point_count(const std::string &command, const std::string &text);

}  // namespace vservo::cli
