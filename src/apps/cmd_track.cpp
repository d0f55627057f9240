// SPDX-License-Identifier: GPL-2.0-or-later
// vservo track: one image-Jacobian tracking run along a motion file.

#include <filesystem>
#include <iostream>

#include "apps/Commands.h"
#include "apps/ShareDirectory.h"
#include "apps/PlotScripts.h"
#include "apps/ProgressLine.h"
#include "apps/TrackingArguments.h"
#include <vservo/io/CommandLine.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/loop/TargetLog.h>
#include <vservo/loop/TrackingLog.h>

namespace vservo::cli {

int run_track(const Arguments &args)
{
  CommandLine cl("track", "Moves the marker along the motion file and lets the PA10 follow it with one\n"
                          "image-Jacobian step per pose. Writes DIR/steps.csv, DIR/summary.csv, DIR/targets.csv and\n"
                          "plots of the joints, the tool pose and the tracking error against time.");
  cl.value("motion", "FILE", "marker motion file, one 'X Y Z Roll Pitch Yaw' per line, or a shipped motion's name "
                       "(fast, slow, ...: the motions/ folder of vservo --data-dir)")
      .standard_input()
      .value("points", "1|2|3", "tracked points: 1 = marker origin, 3 = three plate corners, 2 = two of them")
      .one_of({"1", "2", "3"})
      .value("dt", "S", "time step per pose, seconds").within(valid::time_step_s)
      .value("out", "DIR", "output directory (created when missing)");
  declare_tracking_options(cl);
  if (!cl.parse(args))
    return 0;
  TrackingOptions options = tracking_options_from(cl);
  options.points = parse_point_count("track", cl.text("points"));
  options.dt = cl.positive_number("dt");
  const std::filesystem::path out_dir = cl.text("out");
  OutputDirectory out(out_dir, "vservo track", track_output_kinds());
  const MarkerMotion motion = load_motion_file(data_file_argument(cl.text("motion"), "motions", ".txt", "--motion").string());

  ProgressLine progress("track", motion.world_T_marker.size(), "steps");
  const LoopRun run = run_tracking(motion, options, [&](std::size_t done) { progress.update(done); });
  AtomicTextFile steps(out.file("steps.csv"));
  write_tracking_steps(steps.stream(), run.steps);
  steps.commit();
  AtomicTextFile summary(out.file("summary.csv"));
  write_tracking_summary(summary.stream(), {run.summary});
  summary.commit();
  AtomicTextFile targets(out.file("targets.csv"));
  write_targets(targets.stream(), tracked_servoed_points(options.points).names, run.targets, run.targets);
  targets.commit();

  const LoopSummary &s = run.summary;
  std::cout << "motion " << s.motion << ", " << s.points << " point(s), dt " << s.dt << " s: max error "
            << s.max_err_px << " px, rms " << s.rms_err_px << " px, after the move max " << s.max_err_after_px
            << " px, saturated steps " << s.saturated_steps << "/" << run.steps.size() << ", "
            << (s.tracked ? "tracked" : "LOST (" + s.lost_reason + ")") << '\n';
  run_plot_script("plot_tracking.py", {out.file("steps.csv").string(), out.staging().string()});
  out.commit();
  std::cout << "wrote " << (out_dir / "steps.csv").string() << ", " << (out_dir / "summary.csv").string()
            << ", targets.csv and plots in " << out_dir.string() << '\n';
  return 0;
}

}  // namespace vservo::cli
