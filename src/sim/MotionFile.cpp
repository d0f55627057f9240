// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/MotionFile.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <vservo/core/DecimalNumber.h>
#include <vservo/core/NumberFormat.h>
#include <vservo/core/TextInput.h>
#include <vservo/core/ValidRange.h>

namespace vservo {
namespace {

std::runtime_error line_error(const std::string &source, std::size_t line, const std::string &what)
{
  return std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

double parse_field(const std::string &field, const std::string &source, std::size_t line, int column)
{
  static const char *names[] = {"X", "Y", "Z", "Roll", "Pitch", "Yaw"};
  const std::string where = std::string("column ") + std::to_string(column + 1) + " (" + names[column] + "): ";
  const DecimalNumber number = parse_decimal(field);
  if (!number.value)
    throw line_error(source, line, where + number.problem);
  const ValidRange &range = column < 3 ? valid::motion_position_m : valid::motion_angle_rad;
  if (!range.contains(*number.value))
    throw line_error(source, line, where + "expected " + range.text() + ", got " + quoted_excerpt(field));
  return *number.value;
}

}  // namespace

MarkerMotion parse_motion(std::istream &in, const std::string &source)
{
  MarkerMotion motion;
  motion.name = std::filesystem::path(source).stem().string();
  std::string text;
  std::size_t line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    if (line_number == 1)
      strip_utf8_bom(text);
    if (!text.empty() && text.back() == '\r')
      text.pop_back();
    std::istringstream fields(text);
    std::vector<std::string> columns;
    for (std::string field; fields >> field;)
      columns.push_back(field);
    if (columns.empty())
      continue;
    if (columns.size() != 6)
      throw line_error(source, line_number,
                       "expected 6 columns 'X Y Z Roll Pitch Yaw', got " + std::to_string(columns.size()) + ": " +
                           quoted_excerpt(text));
    if (motion.poses.size() == static_cast<std::size_t>(kMaxWorkItems))
      throw line_error(source, line_number,
                       "more than " + std::to_string(kMaxWorkItems) + " poses; a run is limited to " +
                           std::to_string(kMaxWorkItems) + " time steps (split the motion into several files)");
    XyzRpy pose{};
    for (int c = 0; c < 6; ++c)
      pose[c] = parse_field(columns[c], source, line_number, c);
    motion.poses.push_back(pose);
    motion.world_T_marker.push_back(pose_from_xyz_rpy(pose));
  }
  if (in.bad())
    throw std::runtime_error(source + ": read error after line " + std::to_string(line_number));
  if (motion.poses.empty())
    throw line_error(source, std::max<std::size_t>(line_number, 1),
                     std::string(line_number == 0 ? "empty file" : "no poses") +
                         " (expected lines 'X Y Z Roll Pitch Yaw')");
  return motion;
}

MarkerMotion load_motion_file(const std::filesystem::path &path)
{
  std::istringstream in(read_text_input(path, "motion file"));
  return parse_motion(in, is_standard_stream(path) ? "standard input" : path.string());
}

void write_motion(std::ostream &out, const std::vector<XyzRpy> &poses)
{
  for (const XyzRpy &pose : poses)
    for (std::size_t i = 0; i < pose.size(); ++i)
      out << shortest_number(pose[i]) << (i + 1 < pose.size() ? ' ' : '\n');
}

}  // namespace vservo
