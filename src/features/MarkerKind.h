// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The markers the project detects and draws, by their command-line names: the one list of them.

#include <string>
#include <vector>

namespace vservo {

/// The course's markers in its numbering (1, 2a, 2b, 3), then the AprilTag fiducial.
enum class MarkerKind { color, thinline, thickline, texture, apriltag };

/// The command-line names, in the order of MarkerKind: color, thinline, thickline, texture, apriltag.
std::vector<std::string> marker_kind_names();
/// Throws std::invalid_argument listing the valid names.
MarkerKind parse_marker_kind(const std::string &name);
std::string marker_kind_name(MarkerKind kind);

}  // namespace vservo
