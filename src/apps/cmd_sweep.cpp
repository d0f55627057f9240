// SPDX-License-Identifier: GPL-2.0-or-later
// vservo sweep: maximum tracking error against the time step dt.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "apps/Commands.h"
#include "apps/ShareDirectory.h"
#include "apps/PlotScripts.h"
#include "apps/ProgressLine.h"
#include "apps/TrackingArguments.h"
#include <vservo/io/CommandLine.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/loop/TrackingLog.h>

namespace vservo::cli {
namespace {

struct DtSchedule {
  double from = 1.0;
  double step = 0.05;
  double min = 0.005;
};

std::string shortest(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

/// dt values from `from` down in `step` to `step`; below it (in steps of step/10, down to
/// `min`) the sweep goes on only while tracking holds. Refuses a schedule whose runs (each dt
/// `runs_per_dt` times, for every motion and point count) would exceed kMaxWorkItems.
std::vector<double> coarse_dts(const DtSchedule &s, std::size_t runs_per_dt)
{
  const double count = std::floor((s.from - s.step) / s.step + 1e-9) + 1;
  if (count * static_cast<double>(runs_per_dt) > kMaxWorkItems)
    throw UsageError("sweep: --dt-step " + shortest(s.step) + " from --dt-from " +
                     shortest(s.from) + " gives " + std::to_string(static_cast<long long>(count)) + " values of dt, " +
                     std::to_string(static_cast<long long>(count * runs_per_dt)) + " runs with the motions and point "
                     "counts, more than " + std::to_string(kMaxWorkItems) + ": choose a larger --dt-step");
  std::vector<double> dts;
  for (int k = 0;; ++k) {
    const double dt = std::round((s.from - k * s.step) * 1e9) / 1e9;
    if (dt < s.step - 1e-12)
      break;
    dts.push_back(dt);
  }
  return dts;
}

void report(const LoopSummary &s)
{
  std::fprintf(stderr, "  %-12s %d point(s)  dt %.3f s  max error %8.2f px  %s\n", s.motion.c_str(), s.points, s.dt,
               s.max_err_px, s.tracked ? "tracked" : "LOST");
}

}  // namespace

int run_sweep(const Arguments &args)
{
  CommandLine cl("sweep",
                 "Runs the tracking experiment for dt = 1.00, 0.95, ..., 0.05 s and then below 0.05 s in\n"
                 "steps of dt-step/10 until tracking is lost (a tracked point leaves the image) or dt-min\n"
                 "is reached, for every motion and point count. Writes DIR/sweep.csv and DIR/sweep.png\n"
                 "(maximum tracking error against dt per motion and point count).");
  cl.repeated("motion", "FILE", "marker motion file, or a shipped motion's name (fast, slow, ...: the motions/ folder of vservo --data-dir); repeat for several")
      .standard_input()
      .value("points", "LIST", "point counts to run, comma-separated", "1,3")
      .value("dt-from", "S", "largest time step", "1.0").within(valid::time_step_s)
      .value("dt-step", "S", "decrement of the time step", "0.05").within(valid::time_step_s)
      .value("dt-min", "S", "smallest time step tried below dt-step", "0.005").within(valid::time_step_s)
      .value("out", "DIR", "output directory (created when missing)");
  declare_tracking_options(cl);
  if (!cl.parse(args))
    return 0;
  const TrackingOptions base = tracking_options_from(cl);
  DtSchedule schedule{cl.positive_number("dt-from"), cl.positive_number("dt-step"), cl.positive_number("dt-min")};
  if (schedule.step > schedule.from)
    throw UsageError("sweep: --dt-step " + cl.text("dt-step") + " must not exceed --dt-from " + cl.text("dt-from"));
  std::vector<int> point_counts;
  for (const std::string &p : split_list(cl.text("points")))
    point_counts.push_back(parse_point_count("sweep", p));
  const std::filesystem::path out_dir = cl.text("out");
  OutputDirectory out(out_dir, "vservo sweep", sweep_output_kinds());
  std::vector<MarkerMotion> motions;
  for (const std::string &given : cl.all("motion"))
    motions.push_back(load_motion_file(data_file_argument(given, "motions", ".txt", "--motion").string()));

  std::vector<LoopSummary> rows;
  const std::vector<double> dts = coarse_dts(schedule, motions.size() * point_counts.size());
  // Below dt-step the sweep goes on in steps of dt-step/10 while tracking holds: at most 9 more.
  const std::size_t runs_per_motion = point_counts.size() * (dts.size() + 9);
  double total_steps = 0;
  for (const MarkerMotion &motion : motions)
    total_steps += static_cast<double>(runs_per_motion) * static_cast<double>(motion.world_T_marker.size());
  if (total_steps > static_cast<double>(kMaxTotalSteps))
    throw UsageError("sweep: up to " + std::to_string(runs_per_motion * motions.size()) + " runs of " +
                     std::to_string(static_cast<long long>(total_steps)) + " time steps in all (" +
                     std::to_string(dts.size()) + " values of dt, the motions' poses and point counts), more than " +
                     std::to_string(kMaxTotalSteps) + ": choose a larger --dt-step, shorter motions or fewer of them");
  if (total_steps > static_cast<double>(kMaxWorkItems))
    std::cerr << "sweep: up to " << runs_per_motion * motions.size() << " runs, "
            << static_cast<long long>(total_steps) << " time steps in all\n";
  ProgressLine progress("sweep", static_cast<std::size_t>(total_steps), "time steps at most");
  std::size_t steps_done = 0;
  const auto run_one = [&](const MarkerMotion &motion, const TrackingOptions &options) {
    rows.push_back(run_tracking(motion, options).summary);
    report(rows.back());
    steps_done += motion.world_T_marker.size();
    progress.update(steps_done);
  };
  for (const MarkerMotion &motion : motions) {
    for (const int points : point_counts) {
      TrackingOptions options = base;
      options.points = points;
      for (const double dt : dts) {
        options.dt = dt;
        run_one(motion, options);
      }
      const double fine_step = schedule.step / 10;
      for (int k = 1; rows.back().tracked; ++k) {
        options.dt = std::round((schedule.step - k * fine_step) * 1e9) / 1e9;
        if (options.dt < schedule.min - 1e-12)
          break;
        run_one(motion, options);
      }
    }
  }
  AtomicTextFile sweep(out.file("sweep.csv"));
  write_sweep(sweep.stream(), rows);
  sweep.commit();
  run_plot_script("plot_sweep.py", {out.file("sweep.csv").string(), out.file("sweep.png").string()});
  out.commit();
  std::cout << "wrote " << (out_dir / "sweep.csv").string() << " (" << rows.size() << " runs) and "
            << (out_dir / "sweep.png").string() << '\n';
  return 0;
}

}  // namespace vservo::cli
