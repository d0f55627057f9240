// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// CSV logs of the closed loop (the column contracts of `vservo servo`).

#include <array>
#include <ostream>
#include <vector>

#include <vservo/io/OutputFiles.h>
#include <vservo/loop/ServoLoop.h>
#include <vservo/robot/Pa10Model.h>

namespace vservo {

/// LoopStep::camera_twist as six cells, each after a comma.
void write_camera_twist(std::ostream &out, const std::array<double, 6> &twist);

/// steps.csv: step,t,found,detect_ms,err_max_px,det_err_max_px,q1..q7,qd1..qd7,tau_ms,unpainted_px,
/// vx,vy,vz,wx,wy,wz (q when the frame was taken, q_at_image; qd in rad/s; tau_ms the delay the
/// step's move waited for; unpainted_px: pixels of the frame the renderer left black; vx..wz the
/// executed camera twist in the camera frame, m/s and rad/s, camera_twist). det_err_max_px is
/// empty when the marker was not found, err_max_px when a point is behind the camera (both
/// without truth), q and qd for the free camera.
void write_servo_steps(std::ostream &out, const std::vector<LoopStep> &steps);

/// summary.csv: marker,motion,dt,tau,predict,points,max_err_px,rms_err_px,lost_frames,tracked,robot,
/// rms_err_px_after5 (LoopSummary::rms_err_px_after_settling; empty when not a number)
void write_servo_summary(std::ostream &out, const std::vector<LoopSummary> &summaries);

/// limits.csv: marker,motion,dt,tau,predict,points,joint_limit_avoidance,min_joint_margin,
/// min_margin_joint,max_velocity_ratio,mean_detect_ms — the redundancy and limit figures.
void write_servo_limits(std::ostream &out, const std::vector<LoopSummary> &summaries);

/// servo_points.csv: point,x_m,y_m,z_m — the servoed points in the plate frame (tools/ff_bound.py).
void write_servo_points(std::ostream &out, const std::vector<std::string> &names, const std::vector<vpColVector> &points);

/// joint_limits.csv: joint,q_min,q_max,qd_max (rad, rad/s), for scaling the plots.
void write_joint_limits(std::ostream &out, const RobotLimits &limits);

/// The files `vservo servo` writes into its output directory: the CSVs above, the plots of
/// tools/plot_servo.py and the video (*.avi) when --video names a file inside it.
std::vector<OutputKind> servo_output_kinds();

}  // namespace vservo
