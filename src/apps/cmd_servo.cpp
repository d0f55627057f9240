// SPDX-License-Identifier: GPL-2.0-or-later
// vservo servo: closed-loop visual servoing in simulation — render, detect, servo, repeat.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "apps/Commands.h"
#include "apps/PlotScripts.h"
#include "apps/ProgressLine.h"
#include "apps/ServoRequest.h"
#include "apps/ServoScene.h"
#include "apps/ServoWindow.h"
#include <vservo/io/OutputFiles.h>
#include <vservo/loop/ClosedLoopLog.h>
#include <vservo/loop/LoopVideo.h>

namespace vservo::cli {
namespace {

vpColVector twist_of(const LoopStep &step)
{
  return vpColVector(std::vector<double>(step.camera_twist.begin(), step.camera_twist.end()));
}

// The true error as a reader should see it: infinite when a servoed point went behind the
// camera, not a number when the images have no truth (a camera or a video).
std::string error_text(double px)
{
  if (std::isnan(px))
    return "not known (the images have no truth)";
  if (std::isinf(px))
    return "unbounded (a point went behind the camera)";
  std::ostringstream text;
  text << px << " px";
  return text.str();
}

void print_summary(const LoopRun &run, bool tau_per_frame)
{
  const LoopSummary &s = run.summary;
  std::cout << s.marker << " marker, " << s.robot << ", motion " << s.motion << ", dt " << s.dt << " s, tau "
            << s.tau * 1e3 << " ms" << (tau_per_frame ? " (mean of the frames')" : "") << ", predict "
            << s.predict << ", " << s.points << " point(s): max error " << error_text(s.max_err_px)
            << ", rms " << error_text(s.rms_err_px) << ", lost frames " << s.lost_frames << "/" << run.steps.size() << ", "
            << (s.tracked ? "tracked" : "NOT TRACKED") << "\n  max |qd|/limit " << s.max_velocity_ratio
            << ", smallest joint-limit margin " << s.min_joint_margin * 100 << " % of the range (joint "
            << s.min_margin_joint << "), joint-limit avoidance " << (s.joint_limit_avoidance ? "on" : "off")
            << ", detector " << s.mean_detect_ms << " ms/frame\n";
}

}  // namespace

int run_servo(const Arguments &args)
{
  CommandLine cl = servo_command_line();
  if (!cl.parse(args))
    return 0;
  const ServoRequest request = servo_request_from(cl);
  OutputDirectory out(request.out, "vservo servo", servo_output_kinds());
  const std::filesystem::path video_path = request.video;
  const std::filesystem::path video_file =
      video_path.empty() ? video_path : out.place(video_path, {"*.avi", avi_video(), "an AVI video"}, "--video");

  ServoScene scene(request);
  const ClosedLoopOptions &options = scene.options();
  std::optional<LoopVideoWriter> video;
  if (!video_path.empty())
    video.emplace(video_file, std::max(1.0, 1.0 / options.dt), options.camera.image_size);
  std::optional<ServoWindow> window;
  if (request.display)
    window.emplace();
  std::optional<ProgressLine> progress;
  if (scene.motion_poses())
    progress.emplace("servo", *scene.motion_poses(), "steps");
  const LoopObserver observer = [&](const LoopFrame &frame) {
    if (video)
      video->write(frame);
    if (window)
      window->show(annotate_loop_frame(frame),
                   request.dry_run ? std::optional<vpColVector>(twist_of(frame.record)) : std::nullopt);
    if (progress)
      progress->update(static_cast<std::size_t>(frame.step + 1));
  };
  const LoopRun run = scene.run(observer);

  scene.write(out, run);
  print_summary(run, options.tau_per_frame);
  run_plot_script("plot_servo.py", {out.file("steps.csv").string(), out.file("joint_limits.csv").string(),
                                    out.staging().string()});
  if (video)
    video->finish();
  out.commit();
  std::cout << "wrote " << (request.out / "steps.csv").string()
            << ", summary.csv, limits.csv, servo_points.csv, targets.csv and plots in " << request.out.string()
            << (video ? " and the video " + request.video : std::string()) << '\n';
  return 0;
}

}  // namespace vservo::cli
