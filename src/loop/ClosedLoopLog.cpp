// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/ClosedLoopLog.h>

#include <iomanip>

#include <vservo/io/CsvCells.h>
#include <vservo/loop/LogColumns.h>
#include <vservo/loop/TargetLog.h>

namespace vservo {
namespace {

void write_run_key(std::ostream &out, const LoopSummary &s)
{
  out << csv::cell(s.marker) << ',' << csv::cell(s.motion) << ',' << s.dt << ',' << s.tau << ',' << csv::cell(s.predict)
      << ',' << s.points;
}

}  // namespace

void write_camera_twist(std::ostream &out, const std::array<double, 6> &twist)
{
  for (const double v : twist)
    out << ',' << v;
}

void write_servo_steps(std::ostream &out, const std::vector<LoopStep> &steps)
{
  out << csv_header(servo_step_columns()) << '\n';
  out << std::setprecision(10);
  for (const LoopStep &s : steps) {
    out << s.step << ',' << s.t << ',' << (s.found ? 1 : 0) << ',' << s.detect_ms << ',';
    csv::write_number(out, s.err_max_px);
    out << ',';
    csv::write_number(out, s.det_err_max_px);
    for (const double q : s.q_at_image) {
      out << ',';
      csv::write_number(out, q);
    }
    for (const double qd : s.qd) {
      out << ',';
      csv::write_number(out, qd);
    }
    out << ',' << s.tau_ms << ',' << s.unpainted_px;
    write_camera_twist(out, s.camera_twist);
    out << '\n';
  }
}

void write_servo_summary(std::ostream &out, const std::vector<LoopSummary> &summaries)
{
  out << csv_header(servo_summary_columns()) << '\n';
  out << std::setprecision(10);
  for (const LoopSummary &s : summaries) {
    write_run_key(out, s);
    out << ',';
    csv::write_number(out, s.max_err_px);
    out << ',';
    csv::write_number(out, s.rms_err_px);
    out << ',' << s.lost_frames << ',' << (s.tracked ? 1 : 0) << ',' << s.robot << ',';
    csv::write_number(out, s.rms_err_px_after_settling);
    out << '\n';
  }
}

void write_servo_limits(std::ostream &out, const std::vector<LoopSummary> &summaries)
{
  out << csv_header(servo_limits_columns()) << '\n';
  out << std::setprecision(10);
  for (const LoopSummary &s : summaries) {
    write_run_key(out, s);
    out << ',' << (s.joint_limit_avoidance ? "on" : "off") << ',' << s.min_joint_margin << ',' << s.min_margin_joint
        << ',' << s.max_velocity_ratio << ',' << s.mean_detect_ms << '\n';
  }
}

void write_servo_points(std::ostream &out, const std::vector<std::string> &names, const std::vector<vpColVector> &points)
{
  out << csv_header(servo_point_columns()) << '\n';
  out << std::setprecision(10);
  for (std::size_t i = 0; i < points.size(); ++i)
    out << names.at(i) << ',' << points[i][0] << ',' << points[i][1] << ',' << points[i][2] << '\n';
}

void write_joint_limits(std::ostream &out, const RobotLimits &limits)
{
  out << csv_header(joint_limit_columns()) << '\n';
  out << std::setprecision(10);
  for (unsigned int i = 0; i < limits.position_min.size(); ++i)
    out << i + 1 << ',' << limits.position_min[i] << ',' << limits.position_max[i] << ',' << limits.velocity_max[i]
        << '\n';
}

std::vector<OutputKind> servo_output_kinds()
{
  return {csv_kind("steps.csv", "step,t,found"),
          csv_kind("summary.csv", "marker,motion,dt,tau,predict,points,max_err_px"),
          csv_kind("limits.csv", "marker,motion,dt,tau,predict,points,joint_limit_avoidance"),
          csv_kind("joint_limits.csv", "joint,q_min,q_max"),
          csv_kind("servo_points.csv", "point,x_m,y_m,z_m"),
          targets_output_kind(),
          image_kind("error.png"),
          image_kind("joints.png"),
          image_kind("velocities.png"),
          {"*.avi", avi_video(), "an AVI video"}};
}

}  // namespace vservo
