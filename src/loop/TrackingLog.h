// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// CSV logs of the tracking experiment (the column contracts of `vservo track` / `sweep`).

#include <ostream>
#include <vector>

#include <vservo/io/OutputFiles.h>
#include <vservo/loop/ServoLoop.h>

namespace vservo {

/// steps.csv: step,t,q1..q7,tool_x..tool_yaw,cam_x..cam_yaw,err_max_px,err_after_max_px,vel_ratio_max,saturated,
/// vx,vy,vz,wx,wy,wz. q, tool and cam after the step's move (q_after_move, tool_after, camera_after);
/// err_max_px and err_after_max_px empty when a point was behind the camera; vel_ratio_max the
/// requested step's (requested_velocity_ratio); vx..wz the executed camera twist (camera_twist).
void write_tracking_steps(std::ostream &out, const std::vector<LoopStep> &steps);

/// steps.csv's joint cells are empty for the free camera, whose tool pose is the camera pose.
/// summary.csv: motion,points,dt,max_err_px,rms_err_px,max_err_after_px,saturated_steps,tracked,robot
void write_tracking_summary(std::ostream &out, const std::vector<LoopSummary> &summaries);

/// sweep.csv: motion,points,dt,max_err_px,rms_err_px,saturated_steps,tracked,robot
void write_sweep(std::ostream &out, const std::vector<LoopSummary> &summaries);

/// The files `vservo track` writes into its output directory: the CSVs above and the plots
/// of tools/plot_tracking.py.
std::vector<OutputKind> track_output_kinds();

/// The files of `vservo sweep`: sweep.csv and tools/plot_sweep.py's sweep.png.
std::vector<OutputKind> sweep_output_kinds();

}  // namespace vservo
