// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/TargetLog.h>

#include <iomanip>
#include <stdexcept>

#include <vservo/loop/LogColumns.h>

namespace vservo {

void write_targets(std::ostream &out, const std::vector<std::string> &names, const std::vector<cv::Point2d> &desired,
                   const std::vector<cv::Point2d> &exact)
{
  if (desired.size() != names.size() || (!exact.empty() && exact.size() != names.size()))
    throw std::invalid_argument("targets: " + std::to_string(names.size()) + " names, " +
                                std::to_string(desired.size()) + " desired and " + std::to_string(exact.size()) +
                                " exact points");
  out << csv_header(target_columns()) << '\n';
  out << std::setprecision(10);
  for (std::size_t i = 0; i < names.size(); ++i) {
    out << names[i] << ',' << desired[i].x << ',' << desired[i].y << ',';
    if (!exact.empty())
      out << exact[i].x << ',' << exact[i].y;
    else
      out << ',';
    out << '\n';
  }
}

OutputKind targets_output_kind() { return csv_kind("targets.csv", "point,u_px,v_px"); }

}  // namespace vservo
