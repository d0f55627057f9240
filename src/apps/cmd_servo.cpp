// SPDX-License-Identifier: GPL-2.0-or-later
// vservo servo: closed-loop visual servoing in simulation — render, detect, servo, repeat.

#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include <visp3/core/vpImageConvert.h>

#include "apps/CameraArguments.h"
#include "apps/Commands.h"
#include "apps/DesiredFeaturesFile.h"
#include <vservo/io/InterruptRequest.h>
#include "apps/LoopChoices.h"
#include "apps/PlotScripts.h"
#include "apps/ProgressLine.h"
#include "apps/ServoWindow.h"
#include "apps/ShareDirectory.h"
#include "apps/TrackingArguments.h"
#include <vservo/core/TextList.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/io/CommandLine.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/loop/CameraImageSource.h>
#include <vservo/loop/ClosedLoopLog.h>
#include <vservo/loop/DetectionTiming.h>
#include <vservo/loop/LoopVideo.h>
#include <vservo/loop/ServoLoop.h>
#include <vservo/loop/TargetLog.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>

namespace vservo::cli {
namespace {

// An optional value without default: empty when not given.
std::string optional_text(const CommandLine &cl, const std::string &name) { return cl.has(name) ? cl.text(name) : ""; }

/// --config: empty (the compiled-in defaults), a file, or a shipped config's name.
std::string config_argument(const std::string &given)
{
  return given.empty() ? given : data_file_argument(given, "config", ".yml", "--config").string();
}

ImageDegradation degradation_from(const CommandLine &cl)
{
  ImageDegradation d;
  d.illumination_gain = cl.number("light-gain");
  d.blur_sigma_px = cl.number("blur");
  d.noise_sigma = cl.number("noise");
  return d;
}

std::vector<RobotKind> servo_robots()
{
  return {RobotKind::pa10, RobotKind::camera, RobotKind::viper850, RobotKind::afma6, RobotKind::none};
}

void declare_servo_options(CommandLine &cl)
{
  cl.value("marker", join_list(marker_kind_names(), "|"), "marker to servo on (its detector and its artwork)")
      .value("motion", "FILE", "marker motion file of the rendered scene, one 'X Y Z Roll Pitch Yaw' per line, or a "
                       "shipped motion's name (fast, slow, ...: the motions/ folder of vservo --data-dir); required "
                       "unless --camera", std::nullopt, true)
      .standard_input()
      .value("camera", "N|PATH",
             "the frames of a live camera (an index or /dev/videoN) or of a video file instead of the rendered "
             "scene, until it ends (Ctrl-C stops a camera); needs --robot none (the robots are simulated)",
             std::nullopt, true)
      .value("desired", "FILE.csv",
             "the desired features: the first row with found = 1 of a detections CSV that vservo detect wrote "
             "with the marker held where it should be (its points p1..p4 and c, not the undistorted ones); "
             "default: the first frame's detection",
             std::nullopt, true)
      .value("dt", "S|auto",
             "time step per pose in seconds; auto = smallest multiple of 0.05 s >= 3 tau; in a dry run (robot "
             "none: nothing waits for the detector) 0.05 s, or a camera's or video's frame period",
             "auto")
      .within(valid::time_step_s)
      .value("points", "1|2|3|4",
             "servoed points: 1 = centre c, 2 = p1,p3 (diagonal), 3 = p1,p2,p4, 4 = p1..p4 (3 corners of the "
             "plate are near-singular for this camera, see docs/closed_loop.md)",
             "4")
      .value("robot", join_list(robot_option_names(servo_robots()), "|"),
             "the PA10 carrying the camera, a free-flying camera without limits (vpSimulatorCamera), ViSP's "
             "simulated Viper 850 arm or Afma6 gantry (vpSimulatorViper850, vpSimulatorAfma6: they run in real "
             "time), or none: a dry run, nothing moves; each frame's camera twist of one vpServo step on its "
             "detection (lambda = servo-gain / dt, the interaction matrix at the current features) is logged "
             "(vx..wz) and drawn by --display, and --tau, --predict, --model, --iterations, --limit and --damping "
             "do not apply",
             "pa10")
      .value_alias("camera", kFreeCameraOption)
      .value("tau", "auto|frame|S",
             "detection delay: auto = the detector's mean time measured on this motion in tracking mode, frame = "
             "each frame's own measured detection time (the robot moves for dt - tau_k), or seconds",
             "auto")
      .within(valid::detection_delay_s)
      .value("predict", "none|ff|pose|adaptive",
             "delay compensation: where the servoed points will be at the next image; ff = each point moves on "
             "by its last displacement, pose = the points move on rigidly (constant-velocity marker pose), "
             "adaptive = rigidly at constant velocity or constant acceleration, whichever predicted the recent "
             "images better",
             "ff")
      .value("depth", "z|pose|true", "depth Z of each feature point, which the interaction matrix uses: --z, from "
             "the marker pose estimated from the detection, or the simulation's true depth", "z")
      .value("z", "METRES", "depth in metres that the depth source 'z' assumes (the image Jacobian's depth)", "0.5")
      .within(valid::jacobian_depth_m)
      .value("model", "pose|features",
             "the servoed points in 3-D that the prediction and the step work on: placed by the marker pose "
             "estimated from the detection, or the features back-projected to their depth",
             "pose")
      .value("servo-gain", "G",
             "fraction of the predicted feature error one step removes (vpServo's lambda x move time)", "1")
      .within(valid::servo_gain)
      .value("iterations", "N", "task evaluations per step on the predicted points (1 = one classical IBVS step)",
             "3")
      .within(valid::servo_iterations)
      .value("joint-limit-avoidance", "on|off", "secondary task pulling a joint out of its activation zone", "on")
      .value("joint-limit-zone", "FRACTION", "activation zone at each end of a joint's range, as a fraction of it",
             "0.1")
      .within(valid::joint_limit_zone)
      .value("joint-limit-gain", "PER_S", "a joint d rad deep in its zone is pulled back at gain x d rad/s", "1")
      .within(valid::joint_limit_gain)
      .value("joint-weights", "velocity|sqrt-velocity|equal",
             "among equally good steps, the least norm in joint rates scaled by the velocity limit, by its "
             "square root, or unscaled",
             "equal")
      .value("limit", "bounded|scale|clamp",
             "velocity limits: the least-squares step within them, the whole step scaled down, or each joint "
             "clamped; the default differs from track's (scale, the course's one-step law)",
             "bounded")
      .value("damping", "PX_PER_RAD",
             "damp singular values of the image-to-robot Jacobian below this (0 = pure pseudo-inverse)", "1")
      .within(valid::damping_px_per_rad)
      .value("texture", "IMG", "marker artwork instead of the project's own (e.g. ../shared/data/markers/Marker1.ppm)", std::nullopt, true)
      .value("background", "IMG", "background texture (default: the project's own)", std::nullopt, true)
      .value("config", "YAML", "detector parameters: a YAML file, or a shipped config's name (color, texture, ...: the config/ folder of vservo --data-dir); default: compiled-in defaults", std::nullopt, true)
      .standard_input()
      .value("light-gain", "G", "illumination gain applied to every frame", "1")
      .alias("gain")
      .within(valid::illumination_gain)
      .value("blur", "SIGMA_PX", "Gaussian blur of every frame", "0")
      .within(valid::blur_sigma_px)
      .value("noise", "SIGMA", "additive Gaussian sensor noise, grey levels", "0")
      .within(valid::noise_sigma)
      .value("video", "FILE.avi", "write the camera view with detected points and targets drawn", std::nullopt, true)
      .flag("display", "show the camera view in a ViSP window (vpDisplayX, else vpDisplayOpenCV)")
      .value("out", "DIR", "output directory (created when missing)");
  declare_camera_options(cl, simulated_camera_help());
}

// The loop's options but for the timing (dt, tau: choose_timing).
ClosedLoopOptions loop_options_from(const CommandLine &cl)
{
  ClosedLoopOptions options;
  options.camera = simulated_camera_from(cl);
  options.points = std::stoi(cl.choice("points", {"1", "2", "3", "4"}));
  options.robot = robot_from(cl, servo_robots());
  options.predict = parse_prediction(cl.choice("predict", prediction_names()));
  options.depth = parse_depth_source(cl.choice("depth", depth_source_names()));
  options.model = parse_point_model(cl.choice("model", point_model_names()));
  options.z = cl.positive_number("z");
  options.joint_weights = parse_joint_weights(cl.choice("joint-weights", joint_weights_names()));
  ServoStepOptions &step = options.step;
  step.gain = cl.number("servo-gain");
  step.iterations = static_cast<int>(cl.integer("iterations"));
  step.limit = parse_step_limit(cl.choice("limit", step_limit_names()));
  step.joint_limit_avoidance = cl.choice("joint-limit-avoidance", {"on", "off"}) == "on";
  step.avoidance.zone = cl.number("joint-limit-zone");
  step.avoidance.gain = cl.number("joint-limit-gain");
  step.damping = cl.number("damping") / options.camera.parameters.get_px();  // px/rad -> normalised units
  options.tau_per_frame = cl.text("tau") == "frame";
  return options;
}

// --dt and --tau as given: a number, or measured ("auto"; tau also "frame").
struct TimingArguments {
  std::string dt_text, tau_text;
  std::optional<double> dt;
  std::optional<double> tau;
};

TimingArguments timing_arguments_from(const CommandLine &cl)
{
  TimingArguments t{cl.text("dt"), cl.text("tau"), cl.number_unless("dt", "auto"), std::nullopt};
  if (t.tau_text != "auto" && t.tau_text != "frame")
    t.tau = cl.number("tau");
  if (t.tau && t.dt && *t.tau >= *t.dt)
    throw UsageError("servo: --tau " + t.tau_text + " must be smaller than --dt " + t.dt_text +
                     " (the arm moves during dt - tau)");
  return t;
}

// Sets options.tau (given, or the detector's time measured on the motion) and options.dt
// (given, or dt_for_tau), saying what was measured and chosen.
void choose_timing(const TimingArguments &t, const MarkerMotion &motion, SceneRenderer &renderer,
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

// The dry run's law (--robot none): one vpServo step on each frame's detection, the camera
// still, so nothing waits for the detector and there is nothing to predict or plan. Options that
// would shape a move are refused when given: they would be silently without effect.
void set_dry_run_law(const CommandLine &cl, ClosedLoopOptions &options)
{
  for (const char *name : {"tau", "predict", "model", "iterations", "limit", "damping"})
    if (cl.given(name))
      throw UsageError(std::string("servo: --robot none commands one vpServo step on each detection and moves "
                                   "nothing: --") +
                       name + " does not apply");
  options.tau = 0;
  options.tau_per_frame = false;
  options.predict = Prediction::none;
  options.model = PointModel::features;
  options.step.iterations = 1;
  options.step.limit = StepLimit::scale;
  options.step.damping = 0;
}

// The image source's arguments: the rendered scene (--motion) or a camera (--camera), which
// only a dry run can take (what a real camera sees does not follow a simulated robot).
void check_source_arguments(const CommandLine &cl, bool dry_run)
{
  const bool camera = cl.has("camera"), motion = cl.has("motion");
  if (camera && motion)
    throw UsageError("servo: give --motion or --camera, not both");
  if (!camera && !motion)
    throw UsageError("servo: give --motion FILE or --camera N|PATH (the rendered scene or a camera's frames)");
  if (camera && !dry_run)
    throw UsageError("servo: --camera needs --robot none (the robots are simulated: a real camera's view would "
                     "not follow them)");
  if (camera && cl.text("depth") == "true")
    throw UsageError("servo: --depth true needs the rendered scene's truth; a camera has none (--depth z|pose)");
}

// The plate a printed marker is on (vservo texture --print: its artwork over 250 mm).
Plate printed_plate(const MarkerArtwork &artwork)
{
  return Plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
}

// --desired: the detections CSV's first found row, as the servoed points' pixels.
std::vector<cv::Point2d> desired_pixels(const CommandLine &cl, MarkerKind kind, const MarkerArtwork &artwork,
                                        const ClosedLoopOptions &options)
{
  const MarkerDetection desired =
      load_desired_detection(cl.text("desired"), marker_kind_name(kind), artwork, options.camera.parameters);
  std::vector<cv::Point2d> pixels;
  for (const vpImagePoint &p : servoed_pixels(desired, servoed_marker_points(artwork, printed_plate(artwork), options.points)))
    pixels.emplace_back(p.get_u(), p.get_v());
  return pixels;
}

vpColVector twist_of(const LoopStep &step)
{
  return vpColVector(std::vector<double>(step.camera_twist.begin(), step.camera_twist.end()));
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

void write_run(const OutputDirectory &out, const LoopRun &run, const ClosedLoopOptions &options,
               const MarkerArtwork &artwork, const Plate &plate)
{
  write_csv(out.file("steps.csv"), [&](std::ostream &o) { write_servo_steps(o, run.steps); });
  write_csv(out.file("summary.csv"), [&](std::ostream &o) { write_servo_summary(o, {run.summary}); });
  write_csv(out.file("limits.csv"), [&](std::ostream &o) { write_servo_limits(o, {run.summary}); });
  const ServoedPoints points = servoed_marker_points(artwork, plate, options.points);
  write_csv(out.file("servo_points.csv"), [&](std::ostream &o) { write_servo_points(o, points.names, points.in_marker); });
  write_csv(out.file("targets.csv"), [&](std::ostream &o) {
    write_targets(o, points.names, run.targets, run.exact_targets);
  });
  // The free camera and the dry run's still one start where the PA10's camera is and keep the PA10's table.
  const bool arm = options.robot != RobotKind::camera && options.robot != RobotKind::none;
  const RobotLimits &joints = arm ? run.limits : make_pa10_model().limits;
  write_csv(out.file("joint_limits.csv"), [&](std::ostream &o) { write_joint_limits(o, joints); });
}

void print_summary(const LoopRun &run, bool tau_per_frame)
{
  const LoopSummary &s = run.summary;
  std::cout << s.marker << " marker, " << s.robot << ", motion " << s.motion << ", dt " << s.dt << " s, tau "
            << s.tau * 1e3 << " ms" << (tau_per_frame ? " (mean of the frames')" : "") << ", predict "
            << s.predict << ", " << s.points << " point(s): max error " << s.max_err_px
            << " px, rms " << s.rms_err_px << " px, lost frames " << s.lost_frames << "/" << run.steps.size() << ", "
            << (s.tracked ? "tracked" : "NOT TRACKED") << "\n  max |qd|/limit " << s.max_velocity_ratio
            << ", smallest joint-limit margin " << s.min_joint_margin * 100 << " % of the range (joint "
            << s.min_margin_joint << "), joint-limit avoidance " << (s.joint_limit_avoidance ? "on" : "off")
            << ", detector " << s.mean_detect_ms << " ms/frame\n";
}

}  // namespace

int run_servo(const Arguments &args)
{
  CommandLine cl("servo", "Closed-loop visual servoing in simulation: the marker follows the motion file, the\n"
                          "robot's camera view is rendered, the detector finds the marker's points, they become\n"
                          "vpFeaturePoints and a vpServo task moves the robot to keep them at their first-frame\n"
                          "positions. Writes DIR/steps.csv, DIR/summary.csv, DIR/limits.csv, DIR/joint_limits.csv,\n"
                          "DIR/targets.csv and the plots error.png, joints.png, velocities.png (joints only for the PA10).\n"
                          "A dry run (--robot none) moves nothing: on the rendered scene or on a camera's or video's\n"
                          "frames (--camera), each frame's commanded camera twist is logged and shown (docs/robots.md).");
  declare_servo_options(cl);
  if (!cl.parse(args))
    return 0;

  const MarkerKind kind = parse_marker_kind(cl.choice("marker", marker_kind_names()));
  ClosedLoopOptions options = loop_options_from(cl);
  const bool dry_run = options.robot == RobotKind::none;
  check_source_arguments(cl, dry_run);
  if (dry_run)
    set_dry_run_law(cl, options);
  const TimingArguments timing = timing_arguments_from(cl);
  const ImageDegradation degradation = degradation_from(cl);
  const std::filesystem::path out_dir = cl.text("out");
  OutputDirectory out(out_dir, "vservo servo", servo_output_kinds());
  const std::filesystem::path video_path = optional_text(cl, "video");
  const std::filesystem::path video_file =
      video_path.empty() ? video_path : out.place(video_path, {"*.avi", avi_video(), "an AVI video"}, "--video");

  const MarkerArtwork artwork = make_marker_artwork(kind, optional_text(cl, "texture"));
  if (cl.has("desired"))
    options.desired = desired_pixels(cl, kind, artwork, options);
  const std::unique_ptr<MarkerDetector> detector = make_detector(marker_kind_name(kind), config_argument(optional_text(cl, "config")));
  std::optional<CameraImageSource> camera;
  std::optional<MarkerMotion> motion;
  std::optional<SceneRenderer> renderer;
  if (cl.has("camera")) {
    camera.emplace(cl.text("camera"), options.camera.image_size);
    options.dt = timing.dt ? *timing.dt : camera->frame_period().value_or(dt_for_tau(0));
    if (!timing.dt)
      std::cout << "dt auto: " << options.dt << " s ("
                << (camera->frame_period() ? "the camera's frame period" : "the camera reports no frame rate")
                << ")\n";
  } else {
    motion = load_motion_file(data_file_argument(cl.text("motion"), "motions", ".txt", "--motion").string());
    renderer.emplace(options.camera, artwork.image, load_background(optional_text(cl, "background")), degradation);
    if (dry_run)
      options.dt = timing.dt ? *timing.dt : dt_for_tau(0);
    else
      choose_timing(timing, *motion, *renderer, *detector, options);
  }

  std::optional<LoopVideoWriter> video;
  if (!video_path.empty())
    video.emplace(video_file, std::max(1.0, 1.0 / options.dt), options.camera.image_size);
  std::optional<ServoWindow> window;
  if (cl.flag_set("display"))
    window.emplace();
  std::optional<ProgressLine> progress;
  if (motion)
    progress.emplace("servo", motion->world_T_marker.size(), "steps");
  const LoopObserver observer = [&](const LoopFrame &frame) {
    if (video)
      video->write(frame);
    if (window)
      window->show(annotate_loop_frame(frame), dry_run ? std::optional<vpColVector>(twist_of(frame.record)) : std::nullopt);
    if (progress)
      progress->update(static_cast<std::size_t>(frame.step + 1));
  };
  const LoopRun run = camera ? run_on_camera(*camera, artwork, *detector, options, observer)
                             : run_closed_loop(*motion, artwork, *renderer, *detector, options, observer);

  write_run(out, run, options, artwork, renderer ? renderer->marker_plate() : printed_plate(artwork));
  print_summary(run, options.tau_per_frame);
  run_plot_script("plot_servo.py", {out.file("steps.csv").string(), out.file("joint_limits.csv").string(),
                                    out.staging().string()});
  if (video)
    video->finish();
  out.commit();
  std::cout << "wrote " << (out_dir / "steps.csv").string()
            << ", summary.csv, limits.csv, servo_points.csv, targets.csv and plots in " << out_dir.string()
            << (video ? " and the video " + optional_text(cl, "video") : std::string()) << '\n';
  return 0;
}

}  // namespace vservo::cli
