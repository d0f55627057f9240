// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The options `vservo track` and `vservo sweep` share, and the words of --robot (servo's too).

#include <string>
#include <vector>

#include <vservo/io/CommandLine.h>
#include <vservo/loop/TrackingExperiment.h>

namespace vservo::cli {

/// Declares --z, --true-depth, --robot, --limit, --damping, --lost-px, --calibration and --calibration-name.
void declare_tracking_options(CommandLine &cl);

/// Reads them back (dt and points are set by the caller).
TrackingOptions tracking_options_from(const CommandLine &cl);

/// --robot's word for the free camera (RobotKind::camera, whose name in the CSVs stays
/// "camera"): "camera" alone would read as --camera, the camera device; "camera" is accepted
/// as its older name.
inline constexpr const char *kFreeCameraOption = "free-camera";

/// The word --robot takes for `kind`: its robot_kind_name, but free-camera for the camera.
std::string robot_option_name(RobotKind kind);

/// robot_option_name of each of `robots`.
std::vector<std::string> robot_option_names(const std::vector<RobotKind> &robots);

/// --robot's value, one of `robots` (by robot_option_name).
RobotKind robot_from(const CommandLine &cl, const std::vector<RobotKind> &robots);

/// "1", "2" or "3" -> the count; anything else is a UsageError naming `command`.
int parse_point_count(const std::string &command, const std::string &text);

}  // namespace vservo::cli
