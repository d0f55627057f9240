#include "sim/ClosedLoop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "robot/Pa10Kinematics.h"
#include "sim/MarkerPose.h"
#include "sim/PlateGeometry.h"
#include "sim/Scene.h"
#include "sim/ServoController.h"

namespace vservo {
namespace {

constexpr int kCentreIndex = 4;

void check_options(const ClosedLoopOptions &o)
{
  servo_point_indices(o.points);
  if (!(o.dt > 0) || !std::isfinite(o.dt))
    throw std::invalid_argument("closed loop: dt must be > 0 s, got " + std::to_string(o.dt));
  if (!(o.tau >= 0) || !(o.tau < o.dt))
    throw std::invalid_argument("closed loop: tau must satisfy 0 <= tau < dt (the arm moves during dt - tau), got tau " +
                                std::to_string(o.tau) + " s, dt " + std::to_string(o.dt) + " s");
  if (!(o.lost_decay >= 0 && o.lost_decay < 1))
    throw std::invalid_argument("closed loop: lost-marker decay must be in [0, 1), got " + std::to_string(o.lost_decay));
  if (!(o.z > 0) || !(o.lost_px > 0) || !(o.damping >= 0) || !(o.joint_limit_gain >= 0))
    throw std::invalid_argument("closed loop: z, lost_px must be > 0 and damping, joint-limit gain >= 0");
}

cv::Point2d to_point(const vpImagePoint &p) { return {p.get_u(), p.get_v()}; }

// p1..p4 then c, in artwork pixels.
std::vector<cv::Point2d> artwork_points(const MarkerArtwork &artwork)
{
  std::vector<cv::Point2d> points = artwork.reference_points;
  points.push_back(artwork.center);
  return points;
}

std::vector<cv::Point2d> used_detected(const MarkerDetection &d, const std::vector<int> &indices)
{
  std::vector<cv::Point2d> points;
  for (const int i : indices)
    points.push_back(i == kCentreIndex ? to_point(d.center) : to_point(d.points.at(static_cast<std::size_t>(i))));
  return points;
}

// Exact pixel positions of the used points; false when one is behind the camera.
bool exact_projections(const vpHomogeneousMatrix &camera_T_marker, const Plate &plate,
                       const std::vector<cv::Point2d> &art, const std::vector<int> &indices,
                       std::vector<cv::Point2d> &pixels)
{
  pixels.clear();
  bool in_front = true;
  for (const int i : indices) {
    cv::Point2d p;
    in_front = project_plate_point(scene_camera(), camera_T_marker, plate_point(plate, art[i]), p) && in_front;
    pixels.push_back(p);
  }
  return in_front;
}

double max_distance(const std::vector<cv::Point2d> &a, const std::vector<cv::Point2d> &b)
{
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, cv::norm(a[i] - b[i]));
  return worst;
}

bool valid_detection(const MarkerDetection &d) { return d.found && d.points.size() == 4; }

double joint_margin(const JointVector &q, const JointLimits &limits, int &joint)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kPa10Joints; ++i) {
    const double range = limits.position_max[i] - limits.position_min[i];
    const double margin = std::min(q[i] - limits.position_min[i], limits.position_max[i] - q[i]) / range;
    if (margin < smallest) {
      smallest = margin;
      joint = i + 1;
    }
  }
  return smallest;
}

}  // namespace

std::vector<std::string> prediction_names() { return {"none", "ff", "pose"}; }

Prediction parse_prediction(const std::string &name)
{
  if (name == "none")
    return Prediction::none;
  if (name == "ff")
    return Prediction::feed_forward;
  if (name == "pose")
    return Prediction::pose;
  throw std::invalid_argument("unknown prediction '" + name + "'; valid: none, ff, pose");
}

std::string prediction_name(Prediction prediction)
{
  switch (prediction) {
  case Prediction::none:
    return "none";
  case Prediction::feed_forward:
    return "ff";
  case Prediction::pose:
    return "pose";
  }
  throw std::logic_error("unhandled prediction");
}

std::vector<std::string> joint_weights_names() { return {"velocity", "sqrt-velocity", "equal"}; }

JointWeights parse_joint_weights(const std::string &name)
{
  if (name == "sqrt-velocity")
    return JointWeights::sqrt_velocity;
  if (name == "velocity")
    return JointWeights::velocity;
  if (name == "equal")
    return JointWeights::equal;
  throw std::invalid_argument("unknown joint weights '" + name + "'; valid: velocity, sqrt-velocity, equal");
}

std::vector<int> servo_point_indices(int points)
{
  switch (points) {
  case 1:
    return {kCentreIndex};
  case 2:
    return {0, 2};
  case 3:
    return {0, 1, 3};
  default:
    throw std::invalid_argument("number of servoed points must be 1, 2 or 3, got " + std::to_string(points));
  }
}

ClosedLoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                              MarkerDetector &detector, const ClosedLoopOptions &options,
                              const LoopObserver &observer)
{
  check_options(options);
  if (motion.world_T_marker.empty())
    throw std::invalid_argument("motion '" + motion.name + "' has no poses");
  const Pa10Model model = make_pa10_model();
  const std::vector<int> indices = servo_point_indices(options.points);
  const std::vector<cv::Point2d> art = artwork_points(artwork);
  const Plate &plate = renderer.marker_plate();
  const double move_time = options.dt - options.tau;

  ClosedLoopRun run;
  ClosedLoopSummary &summary = run.summary;
  summary.marker = detector.name();
  summary.motion = motion.name;
  summary.dt = options.dt;
  summary.tau = options.tau;
  summary.predict = prediction_name(options.predict);
  summary.points = options.points;
  summary.joint_limit_avoidance = options.joint_limit_avoidance;

  JointVector q = options.start_q;
  std::vector<cv::Point2d> targets, exact_targets;
  MarkerDetection previous;
  std::optional<ServoController> controller;  // made once the first frame gives the targets
  double sum_sq = 0, detect_ms_sum = 0;

  for (std::size_t k = 0; k < motion.world_T_marker.size(); ++k) {
    const vpHomogeneousMatrix world_T_camera_k = world_T_camera(model, q);
    const vpHomogeneousMatrix camera_T_marker = world_T_camera_k.inverse() * motion.world_T_marker[k];
    const cv::Mat image = renderer.render_bgr(world_T_camera_k, motion.world_T_marker[k], k);

    const auto start = std::chrono::steady_clock::now();
    const MarkerDetection detection = valid_detection(previous) ? detector.track(image, previous) : detector.detect(image);
    const double detect_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const bool found = valid_detection(detection);
    previous = found ? detection : MarkerDetection::not_found();

    std::vector<cv::Point2d> exact;
    const bool in_front = exact_projections(camera_T_marker, plate, art, indices, exact);
    if (k == 0) {
      if (!found)
        throw std::runtime_error("the " + detector.name() + " marker is not found in the first frame (q0, first pose of " +
                                 motion.name + "): no targets");
      targets = used_detected(detection, indices);
      exact_targets = exact;
      std::vector<vpColVector> marker_points;
      for (const int i : indices)
        marker_points.push_back(plate_point(plate, art[static_cast<std::size_t>(i)]));
      controller.emplace(options, targets, marker_points);
    }
    const std::vector<cv::Point2d> detected = found ? used_detected(detection, indices) : std::vector<cv::Point2d>{};

    ClosedLoopStep step;
    step.step = static_cast<int>(k);
    step.t = k * options.dt;
    step.found = found;
    step.detect_ms = detect_ms;
    step.q = q;
    step.unpainted_px = renderer.unpainted_pixels();
    step.err_max_px = in_front ? max_distance(exact, exact_targets) : std::numeric_limits<double>::infinity();
    step.det_err_max_px = found ? max_distance(detected, exact) : std::numeric_limits<double>::quiet_NaN();
    step.in_view = in_front && std::all_of(exact.begin(), exact.end(),
                                           [](const cv::Point2d &p) { return inside_image(p.x, p.y); });

    const std::optional<vpHomogeneousMatrix> marker_pose =
        found && options.predict == Prediction::pose
            ? marker_pose_from_detection(detection, artwork, plate, scene_camera())
            : std::nullopt;
    const ServoCommand command = found ? controller->found(q, detected, marker_pose) : controller->lost(q);
    const JointVector &dq = command.dq;
    step.saturated = command.saturated;
    summary.lost_frames += found ? 0 : 1;

    for (int i = 0; i < kPa10Joints; ++i)
      step.qd[i] = dq[i] / move_time;
    step.velocity_ratio = velocity_ratio_max(dq, move_time, model.limits);
    int nearest_limit_joint = 0;
    step.joint_margin = joint_margin(q, model.limits, nearest_limit_joint);
    if (step.joint_margin < summary.min_joint_margin) {
      summary.min_joint_margin = step.joint_margin;
      summary.min_margin_joint = nearest_limit_joint;
    }
    run.steps.push_back(step);

    if (observer)
      observer(LoopFrame{step.step, image, detection, detected, targets, exact});

    summary.max_err_px = std::max(summary.max_err_px, step.err_max_px);
    sum_sq += step.err_max_px * step.err_max_px;
    detect_ms_sum += detect_ms;
    summary.max_velocity_ratio = std::max(summary.max_velocity_ratio, step.velocity_ratio);
    if (!step.in_view || !found || step.err_max_px > options.lost_px)
      summary.tracked = false;

    for (int i = 0; i < kPa10Joints; ++i)
      q[i] += dq[i];
  }
  summary.rms_err_px = std::sqrt(sum_sq / run.steps.size());
  summary.mean_detect_ms = detect_ms_sum / run.steps.size();
  return run;
}

double dt_for_tau(double tau)
{
  if (!(tau >= 0) || !std::isfinite(tau))
    throw std::invalid_argument("dt auto: tau must be a finite number of seconds >= 0, got " + std::to_string(tau));
  constexpr double grid = 0.05, tau_multiple = 3.0;
  // The 1e-9 keeps exact multiples (tau = 1/60 s gives 0.05 s, not 0.1 s).
  return grid * std::max(1.0, std::ceil(tau_multiple * tau / grid - 1e-9));
}

double measure_detection_time(const MarkerMotion &motion, SceneRenderer &renderer, MarkerDetector &detector,
                              int frames)
{
  if (motion.world_T_marker.empty() || frames < 1)
    throw std::invalid_argument("measuring the detection time needs at least one pose and one frame");
  const vpHomogeneousMatrix camera = world_T_camera(make_pa10_model(), pa10_start_configuration());
  std::vector<cv::Mat> images;
  for (int k = 0; k < frames; ++k)
    images.push_back(
        renderer.render_bgr(camera, motion.world_T_marker[static_cast<std::size_t>(k) % motion.world_T_marker.size()]));
  MarkerDetection previous = detector.detect(images.front());  // warm-up: caches, allocations
  double total = 0;
  for (const cv::Mat &image : images) {
    const auto start = std::chrono::steady_clock::now();
    const MarkerDetection d = previous.found ? detector.track(image, previous) : detector.detect(image);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    previous = d;
  }
  return total / frames;
}

}  // namespace vservo
