// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Marker motion files: one pose per line, `X Y Z Roll Pitch Yaw` (whitespace-separated;
// metres and radians, R = Rz(roll) Ry(pitch) Rx(yaw)), the marker frame in world.

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/robot/PoseConversion.h>

namespace vservo {

struct MarkerMotion {
  std::string name;                 ///< file name without directory and extension
  std::vector<XyzRpy> poses;        ///< as written in the file
  std::vector<vpHomogeneousMatrix> world_T_marker;
};

/// Reads a motion file. Blank lines, trailing blanks, CRLF line endings and a UTF-8 BOM are
/// accepted; a line with another column count, anything but a decimal number (hexadecimal,
/// NaN, inf), a position outside valid::motion_position_m or an angle outside
/// valid::motion_angle_rad is an error "file:line: ...", and so are an empty file and more
/// than kMaxWorkItems poses. "-" reads standard input (named "standard input", its motion too).
MarkerMotion load_motion_file(const std::filesystem::path &path);

/// The same from a stream; `source` names it in error messages.
MarkerMotion parse_motion(std::istream &in, const std::string &source);

/// Writes poses in the format load_motion_file reads, each number by shortest_number
/// (core/NumberFormat.h): exactly the value, but noise below 1e-12 written as 0.
void write_motion(std::ostream &out, const std::vector<XyzRpy> &poses);

}  // namespace vservo
