// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/ServoRequest.h"

#include "apps/CameraArguments.h"
#include "apps/LoopChoices.h"
#include "apps/TrackingArguments.h"
#include <vservo/core/TextList.h>
#include <vservo/features/DetectorFactory.h>

namespace vservo::cli {
namespace {

// An optional value without default: empty when not given.
std::string optional_text(const CommandLine &cl, const std::string &name) { return cl.has(name) ? cl.text(name) : ""; }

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

void declare_servo_options(CommandLine &cl, OutOption out)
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
      .value("out", "DIR", "output directory (created when missing)", std::nullopt, out == OutOption::optional);
  declare_camera_options(cl, simulated_camera_help());
}

// The loop's options but for the timing and the desired features (dt, tau, desired: ServoScene).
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

ServoTiming timing_arguments_from(const CommandLine &cl)
{
  ServoTiming t{cl.text("dt"), cl.text("tau"), cl.number_unless("dt", "auto"), std::nullopt};
  if (t.tau_text != "auto" && t.tau_text != "frame")
    t.tau = cl.number("tau");
  if (t.tau && t.dt && *t.tau >= *t.dt)
    throw UsageError("servo: --tau " + t.tau_text + " must be smaller than --dt " + t.dt_text +
                     " (the arm moves during dt - tau)");
  return t;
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

}  // namespace

CommandLine servo_command_line(OutOption out)
{
  CommandLine cl("servo", "Closed-loop visual servoing in simulation: the marker follows the motion file, the\n"
                          "robot's camera view is rendered, the detector finds the marker's points, they become\n"
                          "vpFeaturePoints and a vpServo task moves the robot to keep them at their first-frame\n"
                          "positions. Writes DIR/steps.csv, DIR/summary.csv, DIR/limits.csv, DIR/joint_limits.csv,\n"
                          "DIR/targets.csv and the plots error.png, joints.png, velocities.png (joints only for the PA10).\n"
                          "A dry run (--robot none) moves nothing: on the rendered scene or on a camera's or video's\n"
                          "frames (--camera), each frame's commanded camera twist is logged and shown (docs/robots.md).");
  declare_servo_options(cl, out);
  return cl;
}

ServoRequest servo_request_from(const CommandLine &cl)
{
  ServoRequest request;
  request.kind = parse_marker_kind(cl.choice("marker", marker_kind_names()));
  request.options = loop_options_from(cl);
  request.dry_run = request.options.robot == RobotKind::none;
  check_source_arguments(cl, request.dry_run);
  if (request.dry_run)
    set_dry_run_law(cl, request.options);
  request.timing = timing_arguments_from(cl);
  request.degradation = degradation_from(cl);
  if (cl.has("camera"))
    request.camera = cl.text("camera");
  request.motion = optional_text(cl, "motion");
  if (cl.has("desired"))
    request.desired = cl.text("desired");
  request.texture = optional_text(cl, "texture");
  request.background = optional_text(cl, "background");
  request.config = optional_text(cl, "config");
  request.video = optional_text(cl, "video");
  request.display = cl.flag_set("display");
  request.out = optional_text(cl, "out");
  return request;
}

}  // namespace vservo::cli
