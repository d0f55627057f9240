// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/TrackingLog.h>

#include <cmath>
#include <iomanip>

#include <vservo/io/CsvCells.h>
#include <vservo/loop/ClosedLoopLog.h>
#include <vservo/loop/LogColumns.h>
#include <vservo/loop/TargetLog.h>

namespace vservo {
void write_tracking_steps(std::ostream &out, const std::vector<LoopStep> &steps)
{
  out << csv_header(tracking_step_columns()) << '\n';
  out << std::setprecision(10);
  for (const LoopStep &s : steps) {
    out << s.step << ',' << s.t;
    for (const double q : s.q_after_move) {
      out << ',';
      csv::write_number(out, q);
    }
    for (const double value : s.tool_after)
      out << ',' << value;
    for (const double value : s.camera_after)
      out << ',' << value;
    out << ',';
    csv::write_number(out, s.in_front ? s.err_max_px : std::nan(""));
    out << ',';
    csv::write_number(out, s.in_front ? s.err_after_max_px : std::nan(""));
    out << ',' << s.requested_velocity_ratio << ',' << (s.saturated ? 1 : 0);
    write_camera_twist(out, s.camera_twist);
    out << '\n';
  }
}

void write_tracking_summary(std::ostream &out, const std::vector<LoopSummary> &summaries)
{
  out << csv_header(tracking_summary_columns()) << '\n';
  out << std::setprecision(10);
  for (const LoopSummary &s : summaries)
    out << csv::cell(s.motion) << ',' << s.points << ',' << s.dt << ',' << s.max_err_px << ',' << s.rms_err_px << ','
        << s.max_err_after_px << ',' << s.saturated_steps << ',' << (s.tracked ? 1 : 0) << ',' << s.robot << '\n';
}

void write_sweep(std::ostream &out, const std::vector<LoopSummary> &summaries)
{
  out << csv_header(sweep_columns()) << '\n';
  out << std::setprecision(10);
  for (const LoopSummary &s : summaries)
    out << csv::cell(s.motion) << ',' << s.points << ',' << s.dt << ',' << s.max_err_px << ',' << s.rms_err_px << ','
        << s.saturated_steps << ',' << (s.tracked ? 1 : 0) << ',' << s.robot << '\n';
}

std::vector<OutputKind> track_output_kinds()
{
  return {csv_kind("steps.csv", "step,t,q1"), csv_kind("summary.csv", "motion,points,dt,max_err_px"),
          targets_output_kind(), image_kind("joints.png"), image_kind("tool_pose.png"), image_kind("error.png")};
}

std::vector<OutputKind> sweep_output_kinds()
{
  return {csv_kind("sweep.csv", "motion,points,dt,max_err_px"), image_kind("sweep.png")};
}

}  // namespace vservo
