#include "sim/TrackingExperiment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot/Pa10Kinematics.h"
#include "robot/ServoLaw.h"
#include "sim/Scene.h"

namespace vservo {
namespace {

struct ProjectedPoint {
  double u = 0, v = 0, z = 0;
  bool in_front = false;  ///< in front of the camera: the pixel position is defined
  bool in_image = false;
};

std::vector<ProjectedPoint> project_points(const std::vector<vpPoint> &marker_points,
                                           const vpHomogeneousMatrix &camera_T_marker)
{
  const vpCameraParameters camera = scene_camera();
  std::vector<ProjectedPoint> projected;
  for (const vpPoint &p : marker_points) {
    vpColVector in_marker(4);
    in_marker[0] = p.get_oX();
    in_marker[1] = p.get_oY();
    in_marker[2] = p.get_oZ();
    in_marker[3] = 1;
    const vpColVector in_camera = camera_T_marker * in_marker;
    ProjectedPoint out;
    out.z = in_camera[2];
    out.in_front = project_to_pixel(camera, in_camera, out.u, out.v);
    out.in_image = out.in_front && inside_image(out.u, out.v);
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

bool all_in_front(const std::vector<ProjectedPoint> &points)
{
  return std::all_of(points.begin(), points.end(), [](const ProjectedPoint &p) { return p.in_front; });
}

bool all_in_image(const std::vector<ProjectedPoint> &points)
{
  return std::all_of(points.begin(), points.end(), [](const ProjectedPoint &p) { return p.in_image; });
}

}  // namespace

TrackingRun run_tracking(const MarkerMotion &motion, const TrackingOptions &options,
                         const std::function<void(std::size_t)> &progress)
{
  if (!(options.dt > 0) || !std::isfinite(options.dt))
    throw std::invalid_argument("time step dt must be a finite number > 0 s");
  if (!(options.z > 0) || !std::isfinite(options.z))
    throw std::invalid_argument("image Jacobian depth z must be a finite number > 0 m");
  if (!(options.lost_px > 0))
    throw std::invalid_argument("the lost-tracking bound must be > 0 px");
  const Pa10Model model = make_pa10_model();
  const vpCameraParameters camera = scene_camera();
  const std::vector<vpPoint> marker_points = tracked_marker_points(options.points);

  JointVector q = pa10_start_configuration();
  const auto camera_T = [&](const vpHomogeneousMatrix &world_T_marker) {
    return world_T_camera(model, q).inverse() * world_T_marker;
  };
  const std::vector<ProjectedPoint> targets = project_points(marker_points, camera_T(motion.world_T_marker.front()));
  if (!all_in_image(targets))
    throw std::runtime_error("motion " + motion.name + ": the tracked points are not all in view at the first pose");

  TrackingRun run;
  run.summary.motion = motion.name;
  run.summary.points = options.points;
  run.summary.dt = options.dt;
  double sum_squared = 0;
  int measured = 0;
  for (std::size_t k = 0; k < motion.world_T_marker.size(); ++k) {
    const vpHomogeneousMatrix &world_T_marker = motion.world_T_marker[k];
    TrackingStep step;
    step.step = static_cast<int>(k);
    step.t = static_cast<double>(k) * options.dt;
    const std::vector<ProjectedPoint> before = project_points(marker_points, camera_T(world_T_marker));
    step.in_front = all_in_front(before);
    if (!step.in_front) {
      step.q = q;
      run.steps.push_back(step);
      run.summary.tracked = false;
      break;
    }
    step.err_max_px = max_error(before, targets);

    std::vector<PointDisplacement> displacements;
    for (std::size_t i = 0; i < before.size(); ++i) {
      const double z = options.true_depth ? before[i].z : options.z;
      displacements.push_back({before[i].u - camera.get_u0(), before[i].v - camera.get_v0(), z,
                               targets[i].u - before[i].u, targets[i].v - before[i].v});
    }
    const JointVector dq = image_jacobian_step(model, q, displacements, camera.get_px(), options.damping);
    const LimitedStep limited = limit_joint_step(q, dq, options.dt, model.limits, options.limit);
    for (int j = 0; j < kPa10Joints; ++j)
      q[j] += limited.dq[j];
    step.vel_ratio_max = limited.velocity_ratio_max;
    step.saturated = limited.saturated;

    const std::vector<ProjectedPoint> after = project_points(marker_points, camera_T(world_T_marker));
    step.err_after_max_px = all_in_front(after) ? max_error(after, targets) : std::nan("");
    step.lost = !all_in_image(after) || step.err_max_px > options.lost_px;
    step.q = q;
    step.tool = xyz_rpy_from_pose(world_T_tool(model, q));
    step.camera = xyz_rpy_from_pose(world_T_camera(model, q));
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
