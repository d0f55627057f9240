#include <vservo/loop/ClosedLoop.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <vservo/core/NameTable.h>
#include <vservo/features/FeatureAdapters.h>
#include <vservo/loop/ClosedLoopMetrics.h>
#include <vservo/features/MarkerPose.h>
#include <vservo/sim/PlateGeometry.h>

namespace vservo {
namespace {

constexpr int kCentreIndex = 4;

constexpr NameTable<DepthSource, 3> kDepthSourceNames{
    {{DepthSource::fixed, "z"}, {DepthSource::pose, "pose"}, {DepthSource::truth, "true"}}};
constexpr NameTable<PointModel, 2> kPointModelNames{{{PointModel::pose, "pose"}, {PointModel::features, "features"}}};
constexpr NameTable<JointWeights, 3> kJointWeightsNames{{{JointWeights::velocity, "velocity"},
                                                         {JointWeights::sqrt_velocity, "sqrt-velocity"},
                                                         {JointWeights::equal, "equal"}}};

void check_options(const ClosedLoopOptions &o, const SceneRenderer &renderer)
{
  servo_point_indices(o.points);
  if (o.camera.image_size != renderer.image_size())
    throw std::invalid_argument("closed loop: the loop's camera takes " + std::to_string(o.camera.image_size.width) +
                                " x " + std::to_string(o.camera.image_size.height) + " px images, the renderer's " +
                                std::to_string(renderer.image_size().width) + " x " +
                                std::to_string(renderer.image_size().height) +
                                " px (ClosedLoopOptions::camera unset? course_camera() is the course's)");
  if (!(o.dt > 0) || !std::isfinite(o.dt))
    throw std::invalid_argument("closed loop: dt must be > 0 s, got " + std::to_string(o.dt));
  if (!o.tau_per_frame && (!(o.tau >= 0) || !(o.tau < o.dt)))
    throw std::invalid_argument("closed loop: tau must satisfy 0 <= tau < dt (the arm moves during dt - tau), got tau " +
                                std::to_string(o.tau) + " s, dt " + std::to_string(o.dt) + " s");
  if (!(o.lost_decay >= 0 && o.lost_decay < 1))
    throw std::invalid_argument("closed loop: lost-marker decay must be in [0, 1), got " + std::to_string(o.lost_decay));
  if (!(o.z > 0) || !std::isfinite(o.z) || !(o.lost_px > 0))
    throw std::invalid_argument("closed loop: z and lost_px must be > 0");
}

// p1..p4 then c, in artwork pixels.
std::vector<cv::Point2d> artwork_points(const MarkerArtwork &artwork)
{
  std::vector<cv::Point2d> points = artwork.reference_points;
  points.push_back(artwork.center);
  return points;
}

std::vector<vpImagePoint> used_detected(const MarkerDetection &d, const std::vector<int> &indices)
{
  std::vector<vpImagePoint> points;
  for (const int i : indices)
    points.push_back(i == kCentreIndex ? d.center : d.points.at(static_cast<std::size_t>(i)));
  return points;
}

std::vector<cv::Point2d> pixels(const std::vector<vpImagePoint> &points)
{
  std::vector<cv::Point2d> out;
  for (const vpImagePoint &p : points)
    out.emplace_back(p.get_u(), p.get_v());
  return out;
}

// Exact pixel positions of the used points; false when one is behind the camera.
bool exact_projections(const vpCameraParameters &camera, const vpHomogeneousMatrix &camera_T_marker,
                       const std::vector<vpColVector> &plate_points, std::vector<cv::Point2d> &out)
{
  out.assign(plate_points.size(), {});
  bool in_front = true;
  for (std::size_t i = 0; i < plate_points.size(); ++i)
    in_front = project_plate_point(camera, camera_T_marker, plate_points[i], out[i]) && in_front;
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

// Depths of the used points: one fixed value, or from a marker pose (estimated or true).
std::vector<double> point_depths(const ClosedLoopOptions &options, const std::optional<vpHomogeneousMatrix> &camera_T_marker,
                                 const std::vector<vpColVector> &plate_points)
{
  std::vector<double> depths(plate_points.size(), options.z);
  if (options.depth == DepthSource::fixed || !camera_T_marker)
    return depths;
  for (std::size_t i = 0; i < plate_points.size(); ++i) {
    vpPoint p(plate_points[i][0], plate_points[i][1], plate_points[i][2]);
    p.track(*camera_T_marker);
    if (p.get_Z() > 0)
      depths[i] = p.get_Z();
  }
  return depths;
}

std::vector<vpPoint> points_in_world(const vpHomogeneousMatrix &world_T_marker, const std::vector<vpColVector> &plate_points)
{
  std::vector<vpPoint> out;
  for (const vpColVector &p : plate_points) {
    const vpColVector w = world_T_marker * vpColVector({p[0], p[1], p[2], 1.0});
    out.emplace_back(w[0], w[1], w[2]);
  }
  return out;
}

std::vector<double> depths_of(const std::vector<vpFeaturePoint> &features)
{
  std::vector<double> depths;
  for (const vpFeaturePoint &f : features)
    depths.push_back(f.get_Z());
  return depths;
}

std::vector<double> joint_weights(JointWeights weights, const RobotLimits &limits)
{
  switch (weights) {
  case JointWeights::equal:
    return {};
  case JointWeights::sqrt_velocity:
    return velocity_limit_weights(limits, 0.5).toStdVector();
  case JointWeights::velocity:
    return velocity_limit_weights(limits, 1.0).toStdVector();
  }
  throw std::logic_error("unhandled joint weights");
}

double joint_margin(const vpColVector &q, const RobotLimits &limits, int &joint)
{
  double smallest = 0.5;
  joint = 0;
  for (unsigned int i = 0; i < q.size(); ++i) {
    const double range = limits.position_max[i] - limits.position_min[i];
    const double margin = std::min(q[i] - limits.position_min[i], limits.position_max[i] - q[i]) / range;
    if (margin < smallest) {
      smallest = margin;
      joint = static_cast<int>(i) + 1;
    }
  }
  return smallest;
}

// Joint values for the log: the robot's joints first, not-a-number for the joints it lacks
// (all of them for the free camera).
JointVector joint_cells(const vpColVector &values)
{
  JointVector cells;
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    cells[i] = i < values.size() ? values[i] : std::numeric_limits<double>::quiet_NaN();
  return cells;
}

// The detector's answer for this frame: tracking from the last one when there is one.
MarkerDetection detect(MarkerDetector &detector, const cv::Mat &image, const MarkerDetection &previous, double &ms)
{
  const auto start = std::chrono::steady_clock::now();
  MarkerDetection d = valid_detection(previous) ? detector.track(image, previous) : detector.detect(image);
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return d;
}

// Which points the loop servoes and where they are on the plate.
struct LoopGeometry {
  std::vector<int> indices;  ///< into p1..p4, c
  const Plate &plate;
  std::vector<vpColVector> plate_points;  ///< metres, plate frame
};

// What one detection gives the loop.
struct Perception {
  std::vector<vpImagePoint> used;      ///< the used points as detected
  std::vector<vpFeaturePoint> features;
  std::vector<vpPoint> points;         ///< the servoed points in the world frame, as this frame shows them
};

// The features and servoed points of a found detection. `last_world_T_marker` (the previous
// frame's pose estimate) is read and replaced by this frame's.
Perception perceive(const MarkerDetection &detection, const MarkerArtwork &artwork, const LoopGeometry &geometry,
                    const ClosedLoopOptions &options, const vpHomogeneousMatrix &world_T_camera,
                    const vpHomogeneousMatrix &camera_T_marker, std::optional<vpHomogeneousMatrix> &last_world_T_marker)
{
  const vpCameraParameters &camera = options.camera.parameters;
  Perception out;
  out.used = used_detected(detection, geometry.indices);
  // Near where the last estimate puts the marker now: the pose does not flip between the
  // two solutions of a plate seen nearly face-on.
  const std::optional<vpHomogeneousMatrix> near =
      last_world_T_marker ? std::optional<vpHomogeneousMatrix>(world_T_camera.inverse() * *last_world_T_marker)
                          : std::nullopt;
  const std::optional<vpHomogeneousMatrix> estimated =
      options.depth == DepthSource::pose || options.model == PointModel::pose
          ? marker_pose_from_detection(detection, artwork, geometry.plate, camera, near)
          : std::nullopt;
  last_world_T_marker = estimated ? std::optional<vpHomogeneousMatrix>(world_T_camera * *estimated) : std::nullopt;
  const std::optional<vpHomogeneousMatrix> depth_pose =
      options.depth == DepthSource::pose    ? estimated
      : options.depth == DepthSource::truth ? std::optional<vpHomogeneousMatrix>(camera_T_marker)
                                            : std::nullopt;
  out.features = to_feature_points(out.used, camera, point_depths(options, depth_pose, geometry.plate_points));
  // Without a pose estimate (the solver failed) the frame falls back to its features.
  out.points = options.model == PointModel::pose && estimated
                   ? points_in_world(world_T_camera * *estimated, geometry.plate_points)
                   : world_points(out.features, world_T_camera);
  return out;
}

// The run's description in its summary; the figures are left to ClosedLoopMetrics.
ClosedLoopSummary run_description(const MarkerDetector &detector, const MarkerMotion &motion,
                                  const ClosedLoopOptions &options, const ServoStepOptions &step_options)
{
  ClosedLoopSummary summary;
  summary.marker = detector.name();
  summary.motion = motion.name;
  summary.robot = robot_kind_name(options.robot);
  summary.dt = options.dt;
  summary.predict = prediction_name(options.predict);
  summary.points = options.points;
  summary.joint_limit_avoidance = step_options.joint_limit_avoidance;
  return summary;
}

}  // namespace

std::vector<std::string> depth_source_names() { return kDepthSourceNames.names(); }

DepthSource parse_depth_source(const std::string &name) { return kDepthSourceNames.parse(name, "depth source"); }

std::vector<std::string> point_model_names() { return kPointModelNames.names(); }

PointModel parse_point_model(const std::string &name) { return kPointModelNames.parse(name, "point model"); }

std::vector<std::string> joint_weights_names() { return kJointWeightsNames.names(); }

JointWeights parse_joint_weights(const std::string &name) { return kJointWeightsNames.parse(name, "joint weights"); }

std::vector<int> servo_point_indices(int points)
{
  switch (points) {
  case 1:
    return {kCentreIndex};
  case 2:
    return {0, 2};
  case 3:
    return {0, 1, 3};
  case 4:
    return {0, 1, 2, 3};
  default:
    throw std::invalid_argument("number of servoed points must be 1, 2, 3 or 4, got " + std::to_string(points));
  }
}

std::vector<vpColVector> servo_plate_points(const MarkerArtwork &artwork, const Plate &plate, int points)
{
  const std::vector<cv::Point2d> art = artwork_points(artwork);
  std::vector<vpColVector> out;
  for (const int i : servo_point_indices(points))
    out.push_back(plate_point(plate, art[static_cast<std::size_t>(i)]));
  return out;
}

std::vector<std::string> servo_point_names(int points)
{
  const char *names[] = {"p1", "p2", "p3", "p4", "c"};
  std::vector<std::string> out;
  for (const int i : servo_point_indices(points))
    out.emplace_back(names[i]);
  return out;
}

ClosedLoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                              MarkerDetector &detector, const ClosedLoopOptions &options,
                              const LoopObserver &observer)
{
  check_options(options, renderer);
  ServoRobot robot = make_robot(options.robot, options.start_q);
  return run_closed_loop(motion, artwork, renderer, detector, robot, options, observer);
}

ClosedLoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                              MarkerDetector &detector, ServoRobot &robot, const ClosedLoopOptions &options,
                              const LoopObserver &observer)
{
  check_options(options, renderer);
  if (motion.world_T_marker.empty())
    throw std::invalid_argument("motion '" + motion.name + "' has no poses");
  if (!robot.model || !robot.actuator)
    throw std::invalid_argument("closed loop: the robot needs both its kinematic model and its actuator");
  const RobotModel &model = *robot.model;
  const LoopGeometry geometry{servo_point_indices(options.points), renderer.marker_plate(),
                              servo_plate_points(artwork, renderer.marker_plate(), options.points)};
  ServoStepOptions step_options = options.step;
  step_options.weights = joint_weights(options.joint_weights, model.limits());

  ClosedLoopRun run;
  run.limits = model.limits();
  ClosedLoopMetrics metrics(run_description(detector, motion, options, step_options), options.lost_px);
  MarkerDetection previous;
  std::optional<ServoController> controller;  // made once the first frame gives the desired features
  TargetPredictor predictor(options.predict);
  std::optional<vpHomogeneousMatrix> last_world_T_marker;  // the last frame's pose estimate
  vpColVector last_velocity(model.dof(), 0.0);

  for (std::size_t k = 0; k < motion.world_T_marker.size(); ++k) {
    // 1. The image from the robot's current pose, and the detector's answer on it.
    const RobotState now = robot.state();
    const vpHomogeneousMatrix &world_T_camera = now.world_T_camera;
    const vpHomogeneousMatrix camera_T_marker = world_T_camera.inverse() * motion.world_T_marker[k];
    const cv::Mat image = renderer.render_bgr(world_T_camera, motion.world_T_marker[k], k);
    double detect_ms = 0;
    const MarkerDetection detection = detect(detector, image, previous, detect_ms);
    const bool found = valid_detection(detection);
    previous = found ? detection : MarkerDetection::not_found();

    // 2. Features and servoed points from the detection; the truth beside them.
    std::vector<cv::Point2d> exact;
    const bool in_front = exact_projections(renderer.camera(), camera_T_marker, geometry.plate_points, exact);
    const Perception seen = found ? perceive(detection, artwork, geometry, options, world_T_camera, camera_T_marker,
                                             last_world_T_marker)
                                  : Perception{};
    if (k == 0) {
      if (!found)
        throw std::runtime_error("the " + detector.name() + " marker is not found in the first frame (q0, first pose of " +
                                 motion.name + "): no desired features");
      run.targets = pixels(seen.used);
      run.exact_targets = exact;
      controller.emplace(seen.features, model.servo_type(), step_options);
    }

    // 3. What the step starts from.
    ClosedLoopStep step;
    step.step = static_cast<int>(k);
    step.t = static_cast<double>(k) * options.dt;
    step.found = found;
    step.detect_ms = detect_ms;
    step.tau_ms = options.tau_per_frame ? detect_ms : options.tau * 1e3;
    const vpColVector &q = now.configuration.joints;
    step.q = joint_cells(q);
    step.unpainted_px = renderer.unpainted_pixels();
    step.err_max_px = in_front ? max_distance(exact, run.exact_targets) : std::numeric_limits<double>::infinity();
    step.det_err_max_px = found ? max_distance(pixels(seen.used), exact) : std::numeric_limits<double>::quiet_NaN();
    step.in_view = in_front && std::all_of(exact.begin(), exact.end(), [&](const cv::Point2d &p) {
                     return inside_image(renderer.image_size(), p.x, p.y);
                   });

    // 4. The move: a servo step on the predicted points, the decayed last velocity while the
    // marker is lost; a frame whose detection outlasts the step leaves no time to move.
    const double move_time = options.dt - step.tau_ms * 1e-3;
    vpColVector velocity(model.dof(), 0.0);
    if (move_time > 0) {
      if (found) {
        const ServoStep servo = controller->step(model, now, predictor.predict(seen.points), move_time,
                                                 depths_of(seen.features));
        velocity = servo.velocity;
        step.saturated = servo.limited;
      } else {
        predictor.forget();
        last_world_T_marker.reset();
        velocity = options.lost_decay * last_velocity;
      }
      velocity = robot.move(velocity, move_time);
    }
    last_velocity = velocity;

    // 5. The record.
    step.qd = joint_cells(q.size() ? velocity : vpColVector());
    step.velocity_ratio = velocity_limit_ratio(velocity, model.limits());
    step.joint_margin = joint_margin(q, model.limits(), step.margin_joint);
    run.steps.push_back(step);
    metrics.add(step);
    if (observer)
      observer(LoopFrame{step.step, image, detection, pixels(seen.used), run.targets, exact});
  }
  run.summary = metrics.summary();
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
  const std::size_t poses = motion.world_T_marker.size();
  if (poses < 2 || frames < 1)
    throw std::invalid_argument("measuring the detection time needs a motion of at least two poses and one frame");
  const vpHomogeneousMatrix start_camera = make_robot(RobotKind::pa10, pa10_start_configuration()).state().world_T_camera;
  const vpHomogeneousMatrix marker_T_camera = motion.world_T_marker.front().inverse() * start_camera;
  // The camera that kept the first view of the marker one pose ago: the lag of a loop that
  // follows perfectly, so consecutive views move by what the loop's views move by.
  const auto view = [&](std::size_t k) {
    const std::size_t held = k == 0 ? 0 : k - 1;
    return renderer.render_bgr(motion.world_T_marker[held] * marker_T_camera, motion.world_T_marker[k], k);
  };
  const std::size_t pairs = std::min<std::size_t>(static_cast<std::size_t>(frames), poses - 1);
  double total = 0;
  for (std::size_t p = 0; p < pairs; ++p) {
    const std::size_t k = 1 + p * (poses - 1) / pairs;
    const MarkerDetection first = detector.detect(view(k - 1));  // unmeasured: what the loop tracks from
    const cv::Mat image = view(k);
    double ms = 0;
    detect(detector, image, valid_detection(first) ? first : MarkerDetection::not_found(), ms);
    total += ms;
  }
  return total / static_cast<double>(pairs) * 1e-3;
}

}  // namespace vservo
