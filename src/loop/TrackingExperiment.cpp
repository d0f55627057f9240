#include <vservo/loop/TrackingExperiment.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <vservo/camera/CameraProjection.h>
#include <vservo/control/TargetPrediction.h>
#include <vservo/sim/Scene.h>

namespace vservo {
namespace {

struct ProjectedPoint {
  double x = 0, y = 0, Z = 0;  ///< normalised coordinates and the true depth
  double u = 0, v = 0;
  bool in_front = false;   ///< in front of the camera: the pixel position is defined
  bool in_image = false;
};

std::vector<ProjectedPoint> project(const CameraModel &camera, std::vector<vpPoint> marker_points,
                                    const vpHomogeneousMatrix &camera_T_marker)
{
  std::vector<ProjectedPoint> projected;
  for (vpPoint &p : marker_points) {
    p.track(camera_T_marker);
    ProjectedPoint out;
    out.x = p.get_x();
    out.y = p.get_y();
    out.Z = p.get_Z();
    out.in_front = out.Z > 1e-9;
    const cv::Point2d pixel = pixel_of(camera.parameters, out.x, out.y);
    out.u = pixel.x;
    out.v = pixel.y;
    out.in_image = out.in_front && inside_image(camera.image_size, out.u, out.v);
    projected.push_back(out);
  }
  return projected;
}

double max_error(const std::vector<ProjectedPoint> &points, const std::vector<ProjectedPoint> &targets)
{
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    worst = std::max(worst, std::hypot(points[i].u - targets[i].u, points[i].v - targets[i].v));
  return worst;
}

bool all_of(const std::vector<ProjectedPoint> &points, bool ProjectedPoint::*property)
{
  return std::all_of(points.begin(), points.end(), [&](const ProjectedPoint &p) { return p.*property; });
}

// The features the servo task sees: exact positions, with the depth it is told to assume.
std::vector<vpFeaturePoint> task_features(const std::vector<ProjectedPoint> &points, const TrackingOptions &options)
{
  std::vector<vpFeaturePoint> features;
  for (const ProjectedPoint &p : points) {
    vpFeaturePoint f;
    f.buildFrom(p.x, p.y, options.true_depth ? p.Z : options.z);
    features.push_back(f);
  }
  return features;
}

void record_pose(const RobotState &robot, TrackingStep &step)
{
  step.camera = xyz_rpy_from_pose(robot.world_T_camera);
  step.tool = xyz_rpy_from_pose(robot.world_T_end_effector);
  const vpColVector &q = robot.configuration.joints;
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    step.q[i] = i < q.size() ? q[i] : std::numeric_limits<double>::quiet_NaN();
}

ServoStepOptions course_step(const TrackingOptions &options, const vpCameraParameters &camera)
{
  ServoStepOptions step;
  step.iterations = 1;  // one image-Jacobian step per pose
  step.gain = 1;
  step.damping = options.damping / camera.get_px();  // px/rad -> normalised units
  step.limit = options.limit;
  step.joint_limit_avoidance = false;
  return step;
}

}  // namespace

std::vector<std::string> tracked_point_names(int count)
{
  std::vector<std::string> names;
  for (std::size_t i = 0; i < tracked_marker_points(count).size(); ++i)
    names.push_back("t" + std::to_string(i + 1));
  return names;
}

TrackingRun run_tracking(const MarkerMotion &motion, const TrackingOptions &options,
                         const std::function<void(std::size_t)> &progress)
{
  if (!(options.dt > 0) || !std::isfinite(options.dt))
    throw std::invalid_argument("time step dt must be a finite number > 0 s");
  if (!(options.z > 0) || !std::isfinite(options.z))
    throw std::invalid_argument("image Jacobian depth z must be a finite number > 0 m");
  if (!(options.lost_px > 0))
    throw std::invalid_argument("the lost-tracking bound must be > 0 px");
  if (motion.world_T_marker.empty())
    throw std::invalid_argument("motion " + motion.name + " has no poses");
  check_pinhole_camera(options.camera, "tracking experiment");
  const CameraModel &camera = options.camera;
  const std::vector<vpPoint> marker_points = tracked_marker_points(options.points);
  ServoRobot robot = make_robot(options.robot, pa10_start_configuration());
  RobotState state = robot.state();

  const auto seen = [&](const vpHomogeneousMatrix &world_T_marker) {
    return project(camera, marker_points, state.world_T_camera.inverse() * world_T_marker);
  };
  const std::vector<ProjectedPoint> targets = seen(motion.world_T_marker.front());
  if (!all_of(targets, &ProjectedPoint::in_image))
    throw std::runtime_error("motion " + motion.name + ": the tracked points are not all in view at the first pose");
  ServoController controller(task_features(targets, options), robot.model->servo_type(), course_step(options, camera.parameters));

  TrackingRun run;
  for (const ProjectedPoint &t : targets)
    run.targets.emplace_back(t.u, t.v);
  run.summary.motion = motion.name;
  run.summary.robot = robot_kind_name(options.robot);
  run.summary.points = options.points;
  run.summary.dt = options.dt;
  double sum_squared = 0;
  int measured = 0;
  for (std::size_t k = 0; k < motion.world_T_marker.size(); ++k) {
    const vpHomogeneousMatrix &world_T_marker = motion.world_T_marker[k];
    TrackingStep step;
    step.step = static_cast<int>(k);
    step.t = static_cast<double>(k) * options.dt;
    const std::vector<ProjectedPoint> before = seen(world_T_marker);
    step.in_front = all_of(before, &ProjectedPoint::in_front);
    if (!step.in_front) {
      record_pose(state, step);
      run.steps.push_back(step);
      run.summary.tracked = false;
      run.summary.lost_reason = "a tracked point is behind the camera at pose " + std::to_string(k + 1);
      break;
    }
    step.err_max_px = max_error(before, targets);

    const std::vector<vpFeaturePoint> features = task_features(before, options);
    const ServoStep servo =
        controller.step(*robot.model, state, world_points(features, state.world_T_camera), options.dt);
    robot.move(servo.velocity, options.dt);
    state = robot.state();
    step.vel_ratio_max = velocity_limit_ratio(servo.requested, robot.model->limits());
    step.saturated = servo.limited;

    const std::vector<ProjectedPoint> after = seen(world_T_marker);
    step.err_after_max_px = all_of(after, &ProjectedPoint::in_front) ? max_error(after, targets) : std::nan("");
    record_pose(state, step);
    if (!all_of(after, &ProjectedPoint::in_image))
      run.summary.lost_reason = "a tracked point is outside the image after the move at pose " + std::to_string(k + 1);
    else if (step.err_max_px > options.lost_px)
      run.summary.lost_reason = "the error before the move exceeded " + std::to_string(options.lost_px) +
                                " px at pose " + std::to_string(k + 1);
    step.lost = !run.summary.lost_reason.empty();
    run.steps.push_back(step);

    run.summary.max_err_px = std::max(run.summary.max_err_px, step.err_max_px);
    if (std::isfinite(step.err_after_max_px))
      run.summary.max_err_after_px = std::max(run.summary.max_err_after_px, step.err_after_max_px);
    sum_squared += step.err_max_px * step.err_max_px;
    ++measured;
    run.summary.saturated_steps += step.saturated ? 1 : 0;
    if (progress)
      progress(k + 1);
    if (step.lost) {
      run.summary.tracked = false;
      break;
    }
  }
  run.summary.rms_err_px = measured ? std::sqrt(sum_squared / measured) : 0;
  return run;
}

}  // namespace vservo
