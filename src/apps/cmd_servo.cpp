// vservo servo: closed-loop visual servoing in simulation — render, detect, servo, repeat.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <visp3/core/vpImageConvert.h>
#include <visp3/gui/vpDisplayX.h>

#include "apps/CommandLine.h"
#include "apps/Commands.h"
#include "apps/PlotScripts.h"
#include "apps/ProgressLine.h"
#include "features/DetectorFactory.h"
#include "robot/Pa10Model.h"
#include "sim/BackgroundTexture.h"
#include "sim/ClosedLoop.h"
#include "sim/ClosedLoopLog.h"
#include "sim/LoopVideo.h"
#include "sim/MarkerTextures.h"
#include "sim/OutputFiles.h"

namespace vservo::cli {
namespace {

// An optional value without default: empty when not given.
std::string optional_text(const CommandLine &cl, const std::string &name) { return cl.has(name) ? cl.text(name) : ""; }

std::string joined(const std::vector<std::string> &names)
{
  std::string text;
  for (const std::string &n : names)
    text += (text.empty() ? "" : "|") + n;
  return text;
}

ImageDegradation degradation_from(const CommandLine &cl)
{
  ImageDegradation d;
  d.illumination_gain = cl.number("gain");
  d.blur_sigma_px = cl.number("blur");
  d.noise_sigma = cl.number("noise");
  return d;
}

// A ViSP window showing the annotated camera view, when an X display is available.
class LoopDisplay {
public:
  void show(const LoopFrame &frame)
  {
    vpImageConvert::convert(annotate_loop_frame(frame), image_);
    if (!display_)
      display_ = std::make_unique<vpDisplayX>(image_, -1, -1, "vservo closed loop", vpDisplay::SCALE_AUTO);
    vpDisplay::display(image_);
    vpDisplay::flush(image_);
  }

private:
  vpImage<vpRGBa> image_;
  std::unique_ptr<vpDisplayX> display_;
};

}  // namespace

int run_servo(const Arguments &args)
{
  CommandLine cl("servo", "Closed-loop visual servoing in simulation: the marker follows the motion file, the\n"
                          "PA10's camera view is rendered, the detector finds the marker's points and the\n"
                          "image-Jacobian servo law moves the arm to keep them at their first-frame positions.\n"
                          "Writes DIR/steps.csv, DIR/summary.csv, DIR/limits.csv, DIR/joint_limits.csv and the\n"
                          "plots error.png, joints.png, velocities.png.");
  cl.value("marker", joined(marker_kind_names()), "marker to servo on (its detector and its artwork)")
      .value("motion", "FILE", "marker motion, one 'X Y Z Roll Pitch Yaw' per line")
      .value("dt", "S|auto", "time step per pose in seconds; auto = smallest multiple of 0.05 s >= 3 tau")
      .within(valid::time_step_s)
      .value("points", "1|2|3", "servoed points: 1 = centre c, 2 = p1,p3 (diagonal), 3 = p1,p2,p4", "3")
      .value("tau", "auto|S", "detection delay: auto = the detector's measured mean time, or seconds", "auto")
      .within(valid::detection_delay_s)
      .value("predict", "none|ff|pose",
             "delay compensation beyond dt - tau: ff = feed-forward of the marker's image motion, pose = "
             "constant-velocity extrapolation of the marker's estimated 6-D pose, reached by inverse kinematics",
             "none")
      .value("joint-limit-avoidance", "on|off", "null-space gradient keeping the joints away from their limits", "on")
      .value("joint-limit-gain", "RAD2_PER_S", "gain of the joint-limit avoidance gradient", "0.5")
      .within(valid::joint_limit_gain)
      .value("joint-weights", "velocity|sqrt-velocity|equal",
             "servo step of least norm in joint steps scaled by the velocity limit, by its square root, or unscaled",
             "velocity")
      .value("limit", "scale|clamp", "velocity limiting: scale the whole step or clamp joints one by one", "scale")
      .value("z", "METRES", "depth assumed by the image Jacobian", "0.5")
      .within(valid::jacobian_depth_m)
      .value("damping", "PX_PER_RAD",
             "damp singular values of the image-to-joint Jacobian below this (0 = pure pseudo-inverse)", "30")
      .within(valid::damping_px_per_rad)
      .value("texture", "IMG", "marker artwork instead of the project's own (e.g. ../shared/data/markers/Marker1.ppm)", std::nullopt, true)
      .value("background", "IMG", "background texture (default: the project's own)", std::nullopt, true)
      .value("config", "YAML", "detector parameter file (default: compiled-in defaults)", std::nullopt, true)
      .value("gain", "G", "illumination gain applied to every frame", "1")
      .within(valid::illumination_gain)
      .value("blur", "SIGMA_PX", "Gaussian blur of every frame", "0")
      .within(valid::blur_sigma_px)
      .value("noise", "SIGMA", "additive Gaussian sensor noise, grey levels", "0")
      .within(valid::noise_sigma)
      .value("video", "FILE.avi", "write the camera view with detected points and targets drawn", std::nullopt, true)
      .flag("display", "show the camera view in a ViSP window (when DISPLAY is set)")
      .value("out", "DIR", "output directory (created when missing)");
  if (!cl.parse(args))
    return 0;

  const MarkerKind kind = parse_marker_kind(cl.choice("marker", marker_kind_names()));
  ClosedLoopOptions options;
  const std::string points = cl.choice("points", {"1", "2", "3"});
  options.points = std::stoi(points);
  options.predict = parse_prediction(cl.choice("predict", prediction_names()));
  options.joint_limit_avoidance = cl.choice("joint-limit-avoidance", {"on", "off"}) == "on";
  options.joint_limit_gain = cl.number("joint-limit-gain");
  options.joint_weights = parse_joint_weights(cl.choice("joint-weights", joint_weights_names()));
  options.limit = cl.choice("limit", {"scale", "clamp"}) == "scale" ? LimitMode::scale : LimitMode::clamp;
  options.z = cl.positive_number("z");
  options.damping = cl.number("damping");
  const std::string dt_text = cl.text("dt");
  const std::string tau_text = cl.text("tau");
  const std::optional<double> dt = cl.number_unless("dt", "auto");
  std::optional<double> tau = cl.number_unless("tau", "auto");
  if (tau) {
    if (dt && *tau >= *dt)
      throw UsageError("servo: --tau " + tau_text + " must be smaller than --dt " + dt_text +
                       " (the arm moves during dt - tau)");
  }
  const ImageDegradation degradation = degradation_from(cl);
  const std::filesystem::path out_dir = cl.text("out");
  OutputDirectory out(out_dir, "vservo servo", servo_output_kinds());
  const std::filesystem::path video_path = optional_text(cl, "video");
  const std::filesystem::path video_file =
      video_path.empty() ? video_path : out.place(video_path, {"*.avi", avi_video(), "an AVI video"}, "--video");
  std::optional<LoopVideoWriter> video;
  const MarkerMotion motion = load_motion_file(cl.text("motion"));

  const MarkerArtwork artwork = make_marker_artwork(kind, optional_text(cl, "texture"));
  SceneRenderer renderer(artwork.image, load_background(optional_text(cl, "background")), degradation);
  const std::unique_ptr<MarkerDetector> detector = make_detector(marker_kind_name(kind), optional_text(cl, "config"));

  if (!tau) {
    tau = measure_detection_time(motion, renderer, *detector);
    std::cout << "tau auto: the " << detector->name() << " detector takes " << *tau * 1e3
              << " ms on average (10 frames after a warm-up)\n";
    if (dt && *tau >= *dt)
      throw std::runtime_error("measured detection time tau = " + std::to_string(*tau) + " s is not below --dt " +
                               dt_text + ": choose a larger dt or --dt auto");
  }
  options.tau = *tau;
  options.dt = dt ? *dt : dt_for_tau(*tau);
  if (!dt)
    std::cout << "dt auto: " << options.dt << " s (smallest multiple of 0.05 s >= 3 tau)\n";
  if (!video_path.empty())
    video.emplace(video_file, std::max(1.0, 1.0 / options.dt));

  const bool show = cl.flag_set("display") && std::getenv("DISPLAY") != nullptr;
  LoopDisplay display;
  const std::size_t total = motion.world_T_marker.size();
  ProgressLine progress("servo", total, "steps");
  const LoopObserver observer = [&](const LoopFrame &frame) {
    if (video)
      video->write(frame);
    if (show)
      display.show(frame);
    progress.update(static_cast<std::size_t>(frame.step + 1));
  };
  const ClosedLoopRun run = run_closed_loop(motion, artwork, renderer, *detector, options, observer);

  AtomicTextFile steps(out.file("steps.csv"));
  write_servo_steps(steps.stream(), run.steps);
  steps.commit();
  AtomicTextFile summary(out.file("summary.csv"));
  write_servo_summary(summary.stream(), {run.summary});
  summary.commit();
  AtomicTextFile limits(out.file("limits.csv"));
  write_servo_limits(limits.stream(), {run.summary});
  limits.commit();
  AtomicTextFile joint_limits(out.file("joint_limits.csv"));
  write_joint_limits(joint_limits.stream(), make_pa10_model().limits);
  joint_limits.commit();

  const ClosedLoopSummary &s = run.summary;
  std::cout << s.marker << " marker, motion " << s.motion << ", dt " << s.dt << " s, tau " << s.tau * 1e3
            << " ms, predict " << s.predict << ", " << s.points << " point(s): max error " << s.max_err_px
            << " px, rms " << s.rms_err_px << " px, lost frames " << s.lost_frames << "/" << run.steps.size() << ", "
            << (s.tracked ? "tracked" : "NOT TRACKED") << "\n  max |qd|/limit " << s.max_velocity_ratio
            << ", smallest joint-limit margin " << s.min_joint_margin * 100 << " % of the range (joint "
            << s.min_margin_joint << "), joint-limit avoidance " << (s.joint_limit_avoidance ? "on" : "off")
            << ", detector " << s.mean_detect_ms << " ms/frame\n";
  run_plot_script("plot_servo.py", {out.file("steps.csv").string(), out.file("joint_limits.csv").string(),
                                    out.staging().string()});
  if (video)
    video->finish();
  out.commit();
  std::cout << "wrote " << (out_dir / "steps.csv").string() << ", summary.csv, limits.csv and plots in "
            << out_dir.string() << (video ? " and the video " + optional_text(cl, "video") : std::string()) << '\n';
  return 0;
}

}  // namespace vservo::cli
