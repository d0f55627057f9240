#include "sim/ServoController.h"

#include <stdexcept>

#include "robot/ServoLaw.h"
#include "robot/VelocityLimit.h"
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

ServoController::ServoController(const ClosedLoopOptions &options, std::vector<cv::Point2d> targets)
    : options_(options), model_(make_pa10_model()), targets_(std::move(targets)),
      move_time_(options.dt - options.tau)
{
  if (!(move_time_ > 0))
    throw std::invalid_argument("servo controller: dt - tau must be > 0");
  if (targets_.empty())
    throw std::invalid_argument("servo controller: no target points");
}

ServoCommand ServoController::limited(const JointVector &q, const JointVector &dq)
{
  const LimitedStep step = limit_joint_step(q, dq, move_time_, model_.limits, options_.limit);
  last_dq_ = step.dq;
  return {step.dq, step.saturated};
}

ServoCommand ServoController::found(const JointVector &q, const std::vector<cv::Point2d> &detected)
{
  if (detected.size() != targets_.size())
    throw std::invalid_argument("servo controller: " + std::to_string(detected.size()) + " points for " +
                                std::to_string(targets_.size()) + " targets");
  const vpCameraParameters camera = scene_camera();
  const cv::Point2d principal(camera.get_u0(), camera.get_v0());
  std::vector<PointDisplacement> displacements;
  for (std::size_t i = 0; i < detected.size(); ++i) {
    const cv::Point2d rel = detected[i] - principal;
    cv::Point2d wanted = targets_[i] - detected[i];
    if (options_.predict == Prediction::feed_forward && !previous_points_.empty()) {
      // The marker's own image motion over the last step, assumed to continue over the next.
      const cv::Point2d seen = detected[i] - previous_points_[i];
      const cv::Point2d by_arm(previous_arm_motion_[2 * i], previous_arm_motion_[2 * i + 1]);
      wanted -= seen - by_arm;
    }
    displacements.push_back({rel.x, rel.y, options_.z, wanted.x, wanted.y});
  }
  const vpMatrix Z = image_to_joint_jacobian(model_, q, displacements, camera.get_px());
  vpColVector du(static_cast<unsigned>(2 * displacements.size()));
  for (std::size_t i = 0; i < displacements.size(); ++i) {
    du[2 * i] = displacements[i].du;
    du[2 * i + 1] = displacements[i].dv;
  }
  vpColVector step_q = options_.velocity_weighted
                           ? weighted_damped_least_norm_solve(Z, du, options_.damping, velocity_limit_weights(model_.limits))
                           : damped_least_norm_solve(Z, du, options_.damping);
  if (options_.joint_limit_avoidance)
    step_q += joint_limit_step(Z, q, model_.limits, options_.joint_limit_gain, move_time_);
  JointVector dq{};
  for (int i = 0; i < kPa10Joints; ++i)
    dq[i] = step_q[i];
  const ServoCommand command = limited(q, dq);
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
  return limited(q, dq);
}

}  // namespace vservo
