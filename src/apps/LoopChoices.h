// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The command-line names of the servo loop's choices that `vservo servo` takes: --depth and --model.

#include <string>
#include <vector>

#include <vservo/loop/ServoLoop.h>

namespace vservo::cli {

std::vector<std::string> depth_source_names();  ///< "z", "pose", "true"
DepthSource parse_depth_source(const std::string &name);

std::vector<std::string> point_model_names();  ///< "pose", "features"
PointModel parse_point_model(const std::string &name);

}  // namespace vservo::cli
