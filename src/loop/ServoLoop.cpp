// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/ServoLoop.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <vservo/camera/CameraProjection.h>
#include <vservo/control/JointLimitAvoidance.h>
#include <vservo/core/NumberFormat.h>
#include <vservo/features/FeatureAdapters.h>
#include <vservo/features/MarkerPose.h>
#include <vservo/loop/DetectionTiming.h>
#include <vservo/loop/LoopMetrics.h>

namespace vservo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What the detect stage gives: the servoed points as measured, and the detection behind them.
struct Measurement {
  bool found = false;
  std::vector<cv::Point2d> pixels;      ///< one per servoed point when found (the loop's camera)
  std::vector<cv::Point2d> normalised;  ///< the same in normalised coordinates
  MarkerDetection detection;            ///< not found for a source that measures the points itself
  double detect_ms = 0;
};

// What the features stage gives: the features and the servoed points in 3-D.
struct Perception {
  std::vector<vpFeaturePoint> features;
  std::vector<vpPoint> points;  ///< the servoed points in the world frame, as this frame shows them
};

std::vector<cv::Point2d> pixels(const std::vector<vpImagePoint> &points)
{
  std::vector<cv::Point2d> out;
  for (const vpImagePoint &p : points)
    out.emplace_back(p.get_u(), p.get_v());
  return out;
}

std::vector<double> depths_of(const std::vector<vpFeaturePoint> &features)
{
  std::vector<double> depths;
  for (const vpFeaturePoint &f : features)
    depths.push_back(f.get_Z());
  return depths;
}

// Joint values for the log: the robot's joints first, not-a-number for the joints it lacks
// (all of them for the free camera).
JointVector joint_cells(const vpColVector &values)
{
  JointVector cells;
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    cells[i] = i < values.size() ? values[i] : kNaN;
  return cells;
}

std::array<double, 6> camera_twist(const RobotState &at, const vpColVector &velocity)
{
  const vpColVector twist = at.cVe * (at.eJe * velocity);
  return {twist[0], twist[1], twist[2], twist[3], twist[4], twist[5]};
}

std::string pose_number(std::size_t k) { return std::to_string(k + 1); }

}  // namespace

void check_loop_options(const ServoLoopOptions &o)
{
  if (o.camera.image_size.width <= 0 || o.camera.image_size.height <= 0)
    throw std::invalid_argument("servo loop: the loop's camera has no image size (ServoLoopOptions::camera unset? "
                                "course_camera() is the course's)");
  if (!(o.dt > 0) || !std::isfinite(o.dt))
    throw std::invalid_argument("servo loop: dt must be > 0 s, got " + std::to_string(o.dt));
  if (!o.tau_per_frame && (!(o.tau >= 0) || !(o.tau < o.dt)))
    throw std::invalid_argument("servo loop: tau must satisfy 0 <= tau < dt (the arm moves during dt - tau), got tau " +
                                std::to_string(o.tau) + " s, dt " + std::to_string(o.dt) + " s");
  if (!(o.lost_decay >= 0 && o.lost_decay < 1))
    throw std::invalid_argument("servo loop: lost-marker decay must be in [0, 1), got " + std::to_string(o.lost_decay));
  if (!(o.z > 0) || !std::isfinite(o.z))
    throw std::invalid_argument("servo loop: the image Jacobian's depth z must be a finite number > 0 m");
  if (!(o.lost_px > 0))
    throw std::invalid_argument("servo loop: the lost-tracking bound must be > 0 px");
}

struct ServoLoop::State {
  State(ImageSource &source_, ServoRobot &robot_, const ServoedPoints &points_, const ServoLoopOptions &options_,
        std::optional<LoopDetector> detector_)
      : source(source_), robot(robot_), points(points_), options(options_), detector(detector_),
        predictor(options_.predict), now(robot_.state())
  {
  }

  ImageSource &source;
  ServoRobot &robot;
  const ServoedPoints points;
  const ServoLoopOptions options;
  const std::optional<LoopDetector> detector;
  ServoStepOptions step_options;
  std::optional<LoopMetrics> metrics;
  LoopRun run;
  MarkerDetection previous;                  // the last frame's detection, tracked from
  std::optional<ServoController> controller;  // made once the first frame gives the desired features
  TargetPredictor predictor;
  std::optional<MarkerPoseFollower> pose;     // when the depth or the point model needs the marker pose
  vpColVector last_velocity;
  RobotState now;                            // where the robot is: the next frame is taken from here
  std::size_t k = 0;
  bool ended = false;

  Measurement detect(const Acquisition &frame);
  Perception perceive(const Measurement &measured, const std::optional<vpHomogeneousMatrix> &camera_T_marker);
  void set_desired(const Measurement &measured, const Perception &seen, const std::optional<ExactProjection> &exact);
  vpColVector command(const Measurement &measured, const Perception &seen, LoopStep &step);
  void record_stop_before_move(std::size_t k, LoopStep &step);
  void record_move(const Acquisition &frame, const RobotState &at_image, const vpColVector &velocity, LoopStep &step) const;
  std::string lost_reason(std::size_t k, const LoopStep &step) const;
};

// The detector's answer on the frame (tracking from the last one when there is one), or the
// points the source measured itself.
Measurement ServoLoop::State::detect(const Acquisition &frame)
{
  Measurement m;
  if (frame.measured) {
    m.found = frame.measured->found && frame.measured->normalised.size() == points.size();
    if (m.found) {
      m.normalised = frame.measured->normalised;
      for (const cv::Point2d &p : m.normalised)
        m.pixels.push_back(pixel_of(options.camera.parameters, p.x, p.y));
    }
    return m;
  }
  if (!detector)
    throw std::invalid_argument("servo loop: the source gives images and the loop has no detector");
  m.detection = timed_detection(detector->detector, frame.image, previous, m.detect_ms);
  m.found = has_marker_points(m.detection);
  previous = m.found ? m.detection : MarkerDetection::not_found();
  if (m.found) {
    m.pixels = pixels(servoed_pixels(m.detection, points));
    for (const cv::Point2d &p : m.pixels)
      m.normalised.push_back(normalised_of(options.camera.parameters, p));
  }
  return m;
}

// The features of the measured points and the servoed points in 3-D: placed by the marker pose
// estimated from the detection, or back-projected from the features.
Perception ServoLoop::State::perceive(const Measurement &measured,
                                      const std::optional<vpHomogeneousMatrix> &camera_T_marker)
{
  Perception out;
  const std::optional<vpHomogeneousMatrix> estimated =
      pose && measured.detection.found ? pose->update(measured.detection, now.world_T_camera) : std::nullopt;
  const std::optional<vpHomogeneousMatrix> depth_pose = options.depth == DepthSource::pose    ? estimated
                                                        : options.depth == DepthSource::truth ? camera_T_marker
                                                                                              : std::nullopt;
  const std::vector<double> depths = depth_pose ? point_depths(*depth_pose, points.in_marker, options.z)
                                                : std::vector<double>(points.size(), options.z);
  out.features = to_feature_points(measured.normalised, depths);
  // Without a pose estimate (the solver failed) the frame falls back to its features.
  out.points = options.model == PointModel::pose && estimated
                   ? points_in_world(now.world_T_camera * *estimated, points.in_marker)
                   : world_points(out.features, now.world_T_camera);
  return out;
}

void ServoLoop::State::set_desired(const Measurement &measured, const Perception &seen,
                                   const std::optional<ExactProjection> &exact)
{
  std::vector<vpFeaturePoint> desired;
  if (!options.desired.empty()) {
    if (options.desired.size() != points.size())
      throw std::invalid_argument("servo loop: " + std::to_string(options.desired.size()) + " desired features for " +
                                  std::to_string(points.size()) + " servoed points");
    run.targets = options.desired;
    std::vector<cv::Point2d> normalised;
    for (const cv::Point2d &p : options.desired)
      normalised.push_back(normalised_of(options.camera.parameters, p));
    desired = to_feature_points(normalised, std::vector<double>(points.size(), options.z));
  } else {
    if (!measured.found)
      throw std::runtime_error((detector ? "the " + detector->detector.name() + " marker is not found"
                                         : std::string("the servoed points are not measured")) +
                               " in the first frame (q0, first pose of " + source.name() + "): no desired features");
    run.targets = measured.pixels;
    desired = seen.features;
  }
  if (exact)
    run.exact_targets = exact->pixels;
  controller.emplace(desired, robot.model->servo_type(), step_options);
}

// The move: a servo step on the predicted points, the decayed last velocity while the marker is
// lost; a frame whose detection outlasts the step leaves no time to move. Returns the velocity
// executed.
vpColVector ServoLoop::State::command(const Measurement &measured, const Perception &seen, LoopStep &step)
{
  const RobotModel &model = *robot.model;
  // The interaction matrix takes the features' depths. Points planned on that are the features
  // themselves (back-projected, not moved by a prediction) are at those depths already.
  const bool planned_on_features = options.model == PointModel::features && options.predict == Prediction::none;
  const double move_time = options.dt - step.tau_ms * 1e-3;
  vpColVector velocity(model.dof(), 0.0);
  if (move_time > 0) {
    if (measured.found) {
      const ServoStep servo = controller->step(model, now, predictor.predict(seen.points), move_time,
                                               planned_on_features ? std::vector<double>{} : depths_of(seen.features));
      velocity = servo.velocity;
      step.saturated = servo.limited;
      step.requested_velocity_ratio = velocity_limit_ratio(servo.requested, model.limits());
    } else {
      predictor.forget();
      if (pose)
        pose->forget();
      velocity = options.lost_decay * last_velocity;
    }
    velocity = robot.move(velocity, move_time);
  }
  last_velocity = velocity;
  return velocity;
}

// The course's experiment stops where a point passes behind the camera, before any move.
void ServoLoop::State::record_stop_before_move(std::size_t k, LoopStep &step)
{
  step.err_max_px = std::numeric_limits<double>::infinity();
  step.err_after_max_px = step.det_err_max_px = kNaN;
  step.q_after_move = step.q_at_image;
  step.qd = joint_cells(vpColVector(now.configuration.joints.size(), 0.0));
  step.tool_after = xyz_rpy_from_pose(now.world_T_end_effector);
  step.camera_after = xyz_rpy_from_pose(now.world_T_camera);
  metrics->lose("a tracked point is behind the camera at pose " + pose_number(k));
  ended = true;
}

// What the move did: the velocity executed and its camera twist, where the robot is now, and the
// true error from there (the marker still where the frame saw it).
void ServoLoop::State::record_move(const Acquisition &frame, const RobotState &at_image, const vpColVector &velocity,
                                   LoopStep &step) const
{
  step.qd = joint_cells(at_image.configuration.joints.size() ? velocity : vpColVector());
  step.camera_twist = camera_twist(at_image, velocity);
  step.velocity_ratio = velocity_limit_ratio(velocity, robot.model->limits());
  step.q_after_move = joint_cells(now.configuration.joints);
  step.tool_after = xyz_rpy_from_pose(now.world_T_end_effector);
  step.camera_after = xyz_rpy_from_pose(now.world_T_camera);
  step.err_after_max_px = kNaN;
  if (frame.truth) {
    const ExactProjection after = project_object_points(
        frame.truth->camera, now.world_T_camera.inverse() * frame.truth->world_T_marker, points.in_marker);
    if (after.in_front)
      step.err_after_max_px = max_pixel_distance(after.pixels, run.exact_targets);
    step.in_view_after = after.in_image;
  }
}

// LostRule::stop: why step k lost the tracking, or empty.
std::string ServoLoop::State::lost_reason(std::size_t k, const LoopStep &step) const
{
  if (!step.in_view_after)  // with truth, the error after the move is not a number only behind the camera
    return std::string(std::isnan(step.err_after_max_px) ? "a tracked point is behind the camera after the move"
                                                          : "a tracked point is outside the image after the move") +
           " at pose " + pose_number(k);
  if (step.err_max_px > options.lost_px)
    return "the error before the move exceeded " + shortest_number(options.lost_px) + " px at pose " + pose_number(k);
  return {};
}

ServoLoop::ServoLoop(ImageSource &source, ServoRobot &robot, const ServoedPoints &points,
                     const ServoLoopOptions &options, std::optional<LoopDetector> detector)
{
  check_loop_options(options);
  if (!robot.model || !robot.actuator)
    throw std::invalid_argument("servo loop: the robot needs both its kinematic model and its actuator");
  if (points.size() == 0)
    throw std::invalid_argument("servo loop: no servoed points");
  if (detector && points.detection_indices.size() != points.size())
    throw std::invalid_argument("servo loop: the servoed points do not say which of the detection's points they are");
  state_ = std::make_unique<State>(source, robot, points, options, detector);
  State &s = *state_;
  const RobotModel &model = *robot.model;
  s.step_options = options.step;
  s.step_options.weights = joint_weight_values(options.joint_weights, model.limits());
  s.run.limits = model.limits();
  s.last_velocity = vpColVector(model.dof(), 0.0);
  if (detector && (options.depth == DepthSource::pose || options.model == PointModel::pose))
    s.pose.emplace(detector->artwork, detector->plate, s.options.camera.parameters);
  LoopSummary description;
  description.marker = detector ? detector->detector.name() : "";
  description.motion = source.name();
  description.robot = robot_kind_name(options.robot);
  description.dt = options.dt;
  description.predict = prediction_name(options.predict);
  description.points = static_cast<int>(points.size());
  description.joint_limit_avoidance = s.step_options.joint_limit_avoidance;
  s.metrics.emplace(description, options.lost_px, options.lost_rule);
}

ServoLoop::~ServoLoop() = default;

bool ServoLoop::step(const LoopObserver &observer)
{
  State &s = *state_;
  if (s.ended)
    return false;
  // 1. Acquire: the frame from the robot's current pose.
  const std::optional<Acquisition> frame = s.source.acquire(s.k, s.now.world_T_camera);
  if (!frame) {
    s.ended = true;
    return false;
  }
  const std::size_t k = s.k++;
  const std::optional<vpHomogeneousMatrix> camera_T_marker =
      frame->truth ? std::optional<vpHomogeneousMatrix>(s.now.world_T_camera.inverse() * frame->truth->world_T_marker)
                   : std::nullopt;
  const std::optional<ExactProjection> exact =
      camera_T_marker ? std::optional<ExactProjection>(
                            project_object_points(frame->truth->camera, *camera_T_marker, s.points.in_marker))
                      : std::nullopt;

  // 2. Detect.
  const Measurement measured = s.detect(*frame);

  LoopStep step;
  step.step = static_cast<int>(k);
  step.t = static_cast<double>(k) * s.options.dt;
  step.found = measured.found;
  step.detect_ms = measured.detect_ms;
  step.tau_ms = s.options.tau_per_frame ? measured.detect_ms : s.options.tau * 1e3;
  step.unpainted_px = frame->unpainted_px;
  const RobotState at_image = s.now;
  const vpColVector &q = at_image.configuration.joints;
  step.q_at_image = joint_cells(q);
  step.joint_margin = joint_limit_margin(q, s.robot.model->limits(), step.margin_joint);
  step.in_front = !exact || exact->in_front;
  step.in_view = !exact || exact->in_image;

  if (s.options.lost_rule == LostRule::stop && !step.in_front) {
    s.record_stop_before_move(k, step);
    s.run.steps.push_back(step);
    s.metrics->add(step);
    if (observer)
      observer(LoopFrame{step.step, frame->image, measured.detection, {}, s.run.targets, {}, s.run.steps.back()});
    return false;
  }

  // 3. Features (vpFeaturePoint) and the servoed points in 3-D.
  const Perception seen = measured.found ? s.perceive(measured, camera_T_marker) : Perception{};
  if (k == 0)
    s.set_desired(measured, seen, exact);
  step.err_max_px = !exact                ? kNaN
                    : exact->in_front     ? max_pixel_distance(exact->pixels, s.run.exact_targets)
                                          : std::numeric_limits<double>::infinity();
  step.det_err_max_px = exact && measured.found ? max_pixel_distance(measured.pixels, exact->pixels) : kNaN;

  // 4. Predict, the vpServo task step, and the command to the robot.
  const vpColVector velocity = s.command(measured, seen, step);
  s.now = s.robot.state();

  // 5. The record.
  s.record_move(*frame, at_image, velocity, step);
  if (s.options.lost_rule == LostRule::stop) {
    const std::string reason = s.lost_reason(k, step);
    step.lost = !reason.empty();
    if (step.lost)
      s.metrics->lose(reason);
  }
  s.run.steps.push_back(step);
  s.metrics->add(step);
  if (observer)
    observer(LoopFrame{step.step, frame->image, measured.detection, measured.pixels, s.run.targets,
                       exact ? exact->pixels : std::vector<cv::Point2d>{}, s.run.steps.back()});
  s.ended = step.lost;
  return !s.ended;
}

LoopRun ServoLoop::run() const
{
  LoopRun out = state_->run;
  out.summary = state_->metrics->summary();
  return out;
}

LoopRun run_servo_loop(ServoLoop &loop, const LoopObserver &observer)
{
  while (loop.step(observer)) {
  }
  return loop.run();
}

}  // namespace vservo
