// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/ServoScene.h"

#include <filesystem>
#include <functional>
#include <iostream>
#include <stdexcept>

#include "apps/DesiredFeaturesFile.h"
#include "apps/ShareDirectory.h"
#include <vservo/features/DetectorFactory.h>
#include <vservo/io/InterruptRequest.h>
#include <vservo/loop/ClosedLoopLog.h>
#include <vservo/loop/DetectionTiming.h>
#include <vservo/loop/TargetLog.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>

namespace vservo::cli {
namespace {

/// --config: empty (the compiled-in defaults), a file, or a shipped config's name.
std::string config_argument(const std::string &given)
{
  return given.empty() ? given : data_file_argument(given, "config", ".yml", "--config").string();
}

// The plate a printed marker is on (vservo texture --print: its artwork over 250 mm).
Plate printed_plate(const MarkerArtwork &artwork)
{
  return Plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
}

// --desired: the detections CSV's first found row, as the servoed points' pixels.
std::vector<cv::Point2d> desired_pixels(const std::string &file, MarkerKind kind, const MarkerArtwork &artwork,
                                        const ClosedLoopOptions &options)
{
  const MarkerDetection desired =
      load_desired_detection(file, marker_kind_name(kind), artwork, options.camera.parameters);
  std::vector<cv::Point2d> pixels;
  for (const vpImagePoint &p : servoed_pixels(desired, servoed_marker_points(artwork, printed_plate(artwork), options.points)))
    pixels.emplace_back(p.get_u(), p.get_v());
  return pixels;
}

// Sets options.tau (given, or the detector's time measured on the motion) and options.dt
// (given, or dt_for_tau), saying what was measured and chosen.
void choose_timing(const ServoTiming &t, const MarkerMotion &motion, SceneRenderer &renderer,
                   MarkerDetector &detector, ClosedLoopOptions &options)
{
  if (t.tau) {
    options.tau = *t.tau;
  } else {
    options.tau = measure_detection_time(motion, renderer, detector);
    std::cout << "tau " << t.tau_text << ": the " << detector.name() << " detector takes " << options.tau * 1e3
              << " ms on average on this motion in tracking mode (20 views)"
              << (options.tau_per_frame ? "; each frame's own time is its delay" : "") << "\n";
    if (t.dt && options.tau >= *t.dt)
      throw std::runtime_error("measured detection time tau = " + std::to_string(options.tau) + " s is not below --dt " +
                               t.dt_text + ": choose a larger dt or --dt auto");
  }
  options.dt = t.dt ? *t.dt : dt_for_tau(options.tau);
  if (!t.dt)
    std::cout << "dt auto: " << options.dt << " s (smallest multiple of 0.05 s >= 3 tau)\n";
}

// The dry run on a camera's or a video's frames, until they end or Ctrl-C.
LoopRun run_on_camera(CameraImageSource &source, const MarkerArtwork &artwork, MarkerDetector &detector,
                      const ClosedLoopOptions &options, const LoopObserver &observer)
{
  ServoRobot robot = make_robot(RobotKind::none, options.start_q);
  const Plate plate = printed_plate(artwork);
  ServoLoop loop(source, robot, servoed_marker_points(artwork, plate, options.points), options,
                 LoopDetector{detector, artwork, plate});
  std::cerr << "servo: frames of camera " << source.name() << " until it ends; Ctrl-C stops\n";
  const InterruptRequest interrupt;
  while (!interrupt.requested() && loop.step(observer)) {
  }
  LoopRun run = loop.run();
  if (run.steps.empty())
    throw std::runtime_error("camera " + source.name() + ": no frame was read");
  return run;
}

void write_csv(const std::filesystem::path &path, const std::function<void(std::ostream &)> &write)
{
  AtomicTextFile file(path);
  write(file.stream());
  file.commit();
}

}  // namespace

ServoScene::ServoScene(const ServoRequest &request)
    : artwork_(make_marker_artwork(request.kind, request.texture)), options_(request.options)
{
  if (request.desired)
    options_.desired = desired_pixels(*request.desired, request.kind, artwork_, options_);
  detector_ = make_detector(marker_kind_name(request.kind), config_argument(request.config));
  const ServoTiming &timing = request.timing;
  if (request.camera) {
    camera_.emplace(*request.camera, options_.camera.image_size);
    options_.dt = timing.dt ? *timing.dt : camera_->frame_period().value_or(dt_for_tau(0));
    if (!timing.dt)
      std::cout << "dt auto: " << options_.dt << " s ("
                << (camera_->frame_period() ? "the camera's frame period" : "the camera reports no frame rate")
                << ")\n";
  } else {
    motion_ = load_motion_file(data_file_argument(request.motion, "motions", ".txt", "--motion").string());
    renderer_.emplace(options_.camera, artwork_.image, load_background(request.background), request.degradation);
    if (request.dry_run)
      options_.dt = timing.dt ? *timing.dt : dt_for_tau(0);
    else
      choose_timing(timing, *motion_, *renderer_, *detector_, options_);
  }
}

std::optional<std::size_t> ServoScene::motion_poses() const
{
  return motion_ ? std::optional<std::size_t>(motion_->world_T_marker.size()) : std::nullopt;
}

LoopRun ServoScene::run(const LoopObserver &observer)
{
  return camera_ ? run_on_camera(*camera_, artwork_, *detector_, options_, observer)
                 : run_closed_loop(*motion_, artwork_, *renderer_, *detector_, options_, observer);
}

Plate ServoScene::plate() const { return renderer_ ? renderer_->marker_plate() : printed_plate(artwork_); }

void ServoScene::write(const OutputDirectory &out, const LoopRun &run) const
{
  write_csv(out.file("steps.csv"), [&](std::ostream &o) { write_servo_steps(o, run.steps); });
  write_csv(out.file("summary.csv"), [&](std::ostream &o) { write_servo_summary(o, {run.summary}); });
  write_csv(out.file("limits.csv"), [&](std::ostream &o) { write_servo_limits(o, {run.summary}); });
  const ServoedPoints points = servoed_marker_points(artwork_, plate(), options_.points);
  write_csv(out.file("servo_points.csv"), [&](std::ostream &o) { write_servo_points(o, points.names, points.in_marker); });
  write_csv(out.file("targets.csv"), [&](std::ostream &o) {
    write_targets(o, points.names, run.targets, run.exact_targets);
  });
  // The free camera and the dry run's still one start where the PA10's camera is and keep the PA10's table.
  const bool arm = options_.robot != RobotKind::camera && options_.robot != RobotKind::none;
  const RobotLimits &joints = arm ? run.limits : make_pa10_model().limits;
  write_csv(out.file("joint_limits.csv"), [&](std::ostream &o) { write_joint_limits(o, joints); });
}

}  // namespace vservo::cli
