#include "sim/ServoController.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "robot/CameraPoseStep.h"
#include "robot/Pa10Kinematics.h"
#include "robot/ServoLaw.h"
#include "robot/VelocityLimit.h"
#include "sim/MarkerPose.h"
#include "sim/PlateGeometry.h"
#include "sim/Scene.h"

namespace vservo {
namespace {

vpColVector to_col(const JointVector &q)
{
  vpColVector c(kPa10Joints);
  for (int i = 0; i < kPa10Joints; ++i)
    c[i] = q[i];
  return c;
}

// Joint-limit avoidance as a projected gradient: h(q) = 1/2 sum ((q_i - mid_i) / half_range_i)^2
// is descended inside the null space of Z, so the image points do not feel it (to first order).
vpColVector joint_limit_step(const vpMatrix &Z, const JointVector &q, const JointLimits &limits, double gain,
                             double move_time)
{
  vpColVector gradient(kPa10Joints);
  for (int i = 0; i < kPa10Joints; ++i) {
    const double mid = 0.5 * (limits.position_max[i] + limits.position_min[i]);
    const double half = 0.5 * (limits.position_max[i] - limits.position_min[i]);
    gradient[i] = (q[i] - mid) / (half * half);
  }
  vpMatrix identity;
  identity.eye(kPa10Joints);
  const vpMatrix null_projector = identity - Z.pseudoInverse() * Z;
  return -gain * move_time * (null_projector * gradient);
}

}  // namespace

ServoController::ServoController(const ClosedLoopOptions &options, std::vector<cv::Point2d> targets,
                                 std::vector<vpColVector> marker_points)
    : options_(options), model_(make_pa10_model()), targets_(std::move(targets)),
      marker_points_(std::move(marker_points)), move_time_(options.dt - options.tau)
{
  if (!(move_time_ > 0))
    throw std::invalid_argument("servo controller: dt - tau must be > 0");
  if (targets_.empty())
    throw std::invalid_argument("servo controller: no target points");
  if (options_.predict == Prediction::pose && marker_points_.size() != targets_.size())
    throw std::invalid_argument("servo controller: the pose prediction needs the marker-frame position of each of the " +
                                std::to_string(targets_.size()) + " target points");
}

ServoCommand ServoController::limited(const JointVector &q, const JointVector &dq)
{
  const LimitedStep step = limit_joint_step(q, dq, move_time_, model_.limits, options_.limit);
  last_dq_ = step.dq;
  return {step.dq, step.saturated};
}

vpColVector ServoController::weights() const
{
  switch (options_.joint_weights) {
  case JointWeights::equal:
    return vpColVector(kPa10Joints, 1.0);
  case JointWeights::sqrt_velocity:
    return velocity_limit_weights(model_.limits, 0.5);
  case JointWeights::velocity:
    return velocity_limit_weights(model_.limits, 1.0);
  }
  throw std::logic_error("unhandled joint weights");
}

JointVector ServoController::image_step(const JointVector &q, const std::vector<cv::Point2d> &at,
                                        const std::vector<cv::Point2d> &wanted, vpMatrix &Z) const
{
  const vpCameraParameters camera = scene_camera();
  const cv::Point2d principal(camera.get_u0(), camera.get_v0());
  std::vector<PointDisplacement> displacements;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const cv::Point2d rel = at[i] - principal;
    displacements.push_back({rel.x, rel.y, options_.z, wanted[i].x, wanted[i].y});
  }
  Z = image_to_joint_jacobian(model_, q, displacements, camera.get_px());
  vpColVector du(static_cast<unsigned>(2 * displacements.size()));
  for (std::size_t i = 0; i < displacements.size(); ++i) {
    du[2 * i] = displacements[i].du;
    du[2 * i + 1] = displacements[i].dv;
  }
  vpColVector step_q = weighted_damped_least_norm_solve(Z, du, options_.damping, weights());
  if (options_.joint_limit_avoidance)
    step_q += joint_limit_step(Z, q, model_.limits, options_.joint_limit_gain, move_time_);
  JointVector dq{};
  for (int i = 0; i < kPa10Joints; ++i)
    dq[i] = step_q[i];
  return dq;
}

std::vector<cv::Point2d> ServoController::projected(const JointVector &q, const vpHomogeneousMatrix &world_T_marker) const
{
  const vpHomogeneousMatrix camera_T_marker = world_T_camera(model_, q).inverse() * world_T_marker;
  std::vector<cv::Point2d> pixels(marker_points_.size());
  for (std::size_t i = 0; i < marker_points_.size(); ++i)
    if (!project_plate_point(scene_camera(), camera_T_marker, marker_points_[i], pixels[i]))
      pixels[i] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  return pixels;
}

double ServoController::worst_target_distance(const std::vector<cv::Point2d> &points) const
{
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    worst = std::max(worst, cv::norm(points[i] - targets_[i]));
  return worst;
}

ServoCommand ServoController::pose_command(const JointVector &q, const vpHomogeneousMatrix &camera_T_marker)
{
  const vpHomogeneousMatrix world_T_marker = world_T_camera(model_, q) * camera_T_marker;
  if (!marker_T_camera_wanted_)
    marker_T_camera_wanted_ = camera_T_marker.inverse();
  const vpHomogeneousMatrix predicted = previous_world_T_marker_
                                            ? extrapolate_constant_velocity(*previous_world_T_marker_, world_T_marker)
                                            : world_T_marker;
  previous_world_T_marker_ = world_T_marker;

  // Candidate 1: inverse kinematics to the camera pose the predicted marker pose needs.
  CameraPoseStepOptions ik;
  ik.weights = weights();
  JointVector to_pose = joint_step_to_camera_pose(model_, q, predicted * *marker_T_camera_wanted_, ik);
  if (options_.joint_limit_avoidance) {
    const vpColVector avoid = joint_limit_step(camera_jacobian_camera(model_, q), q, model_.limits,
                                               options_.joint_limit_gain, move_time_);
    for (int i = 0; i < kPa10Joints; ++i)
      to_pose[i] += avoid[i];
  }
  // Candidate 2: the (damped) image-Jacobian step toward the targets for the points where the
  // predicted marker would put them in the current view. When candidate 1 needs more than
  // the velocity limits allow, scaling it down lags every degree of freedom alike; this one
  // gives up the weakly seen ones (the plate's tilt) first.
  const std::vector<cv::Point2d> at = projected(q, predicted);
  std::vector<cv::Point2d> wanted(at.size());
  for (std::size_t i = 0; i < at.size(); ++i)
    wanted[i] = targets_[i] - at[i];
  vpMatrix Z;
  const JointVector to_points = image_step(q, at, wanted, Z);

  // Keep the candidate whose limited step leaves the predicted marker's points nearer their targets.
  const LimitedStep a = limit_joint_step(q, to_pose, move_time_, model_.limits, options_.limit);
  const LimitedStep b = limit_joint_step(q, to_points, move_time_, model_.limits, options_.limit);
  const auto after = [&](const JointVector &dq) {
    JointVector next = q;
    for (int i = 0; i < kPa10Joints; ++i)
      next[i] += dq[i];
    return worst_target_distance(projected(next, predicted));
  };
  const LimitedStep &chosen = after(a.dq) <= after(b.dq) ? a : b;
  last_dq_ = chosen.dq;
  return {chosen.dq, chosen.saturated};
}

ServoCommand ServoController::found(const JointVector &q, const std::vector<cv::Point2d> &detected,
                                    const std::optional<vpHomogeneousMatrix> &camera_T_marker)
{
  if (detected.size() != targets_.size())
    throw std::invalid_argument("servo controller: " + std::to_string(detected.size()) + " points for " +
                                std::to_string(targets_.size()) + " targets");
  if (options_.predict == Prediction::pose && camera_T_marker)
    return pose_command(q, *camera_T_marker);
  std::vector<cv::Point2d> wanted(detected.size());
  for (std::size_t i = 0; i < detected.size(); ++i) {
    wanted[i] = targets_[i] - detected[i];
    if (options_.predict == Prediction::feed_forward && !previous_points_.empty()) {
      // The marker's own image motion over the last step, assumed to continue over the next.
      const cv::Point2d seen = detected[i] - previous_points_[i];
      const cv::Point2d by_arm(previous_arm_motion_[2 * i], previous_arm_motion_[2 * i + 1]);
      wanted[i] -= seen - by_arm;
    }
  }
  vpMatrix Z;
  const ServoCommand command = limited(q, image_step(q, detected, wanted, Z));
  previous_points_ = detected;
  previous_arm_motion_ = Z * to_col(command.dq);
  return command;
}

ServoCommand ServoController::lost(const JointVector &q)
{
  // Keep the last command's direction, decaying to rest; the prediction restarts once found.
  JointVector dq{};
  for (int i = 0; i < kPa10Joints; ++i)
    dq[i] = options_.lost_decay * last_dq_[i];
  previous_points_.clear();
  previous_world_T_marker_.reset();
  return limited(q, dq);
}

}  // namespace vservo
