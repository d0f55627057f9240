// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/ServoController.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <visp3/visual_features/vpFeatureBuilder.h>

#include <vservo/control/BoundedLeastSquares.h>
#include <vservo/core/NameTable.h>

namespace vservo {
namespace {

constexpr NameTable<StepLimit, 3> kStepLimitNames{
    {{StepLimit::bounded, "bounded"}, {StepLimit::scale, "scale"}, {StepLimit::clamp, "clamp"}}};

struct Bounds {
  vpColVector lower, upper;  ///< on the step (velocity x duration) of each degree of freedom
};

// The velocity limits over `duration` and, for a robot with joints, the position range.
Bounds step_bounds(const RobotModel &model, const vpColVector &q, double duration)
{
  const RobotLimits &limits = model.limits();
  Bounds b{vpColVector(model.dof()), vpColVector(model.dof())};
  for (unsigned int i = 0; i < model.dof(); ++i) {
    b.upper[i] = limits.velocity_max[i] * duration;
    b.lower[i] = -b.upper[i];
    if (q.size() == model.dof()) {
      // A joint outside its range (never after a bounded step) is brought back no faster than allowed.
      b.lower[i] = std::min(std::max(b.lower[i], limits.position_min[i] - q[i]), b.upper[i]);
      b.upper[i] = std::max(std::min(b.upper[i], limits.position_max[i] - q[i]), b.lower[i]);
    }
  }
  return b;
}

bool within(const vpColVector &step, const Bounds &b, double slack = 1e-12)
{
  for (unsigned int i = 0; i < step.size(); ++i)
    if (step[i] < b.lower[i] - slack || step[i] > b.upper[i] + slack)
      return false;
  return true;
}

// The largest alpha in [0, 1] with base + alpha * extra inside the bounds (base is inside).
double largest_fraction(const vpColVector &base, const vpColVector &extra, const Bounds &b)
{
  double alpha = 1;
  for (unsigned int i = 0; i < base.size(); ++i) {
    if (extra[i] > 0 && std::isfinite(b.upper[i]))
      alpha = std::min(alpha, std::max(0.0, (b.upper[i] - base[i]) / extra[i]));
    else if (extra[i] < 0 && std::isfinite(b.lower[i]))
      alpha = std::min(alpha, std::max(0.0, (b.lower[i] - base[i]) / extra[i]));
  }
  return alpha;
}

vpColVector limited_afterwards(const vpColVector &step, const Bounds &b, StepLimit mode)
{
  if (mode == StepLimit::scale)
    return largest_fraction(vpColVector(step.size(), 0.0), step, b) * step;
  vpColVector out = step;
  for (unsigned int i = 0; i < out.size(); ++i)
    out[i] = std::clamp(out[i], b.lower[i], b.upper[i]);
  return out;
}

bool all_in_front(const std::vector<vpFeaturePoint> &features)
{
  return std::all_of(features.begin(), features.end(), [](const vpFeaturePoint &f) { return f.get_Z() > 0; });
}

}  // namespace

std::vector<std::string> step_limit_names() { return kStepLimitNames.names(); }

StepLimit parse_step_limit(const std::string &name) { return kStepLimitNames.parse(name, "velocity limiting"); }

vpColVector velocity_limit_weights(const RobotLimits &limits, double exponent)
{
  const vpColVector &v = limits.velocity_max;
  for (unsigned int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      return {};
  const double slowest = v.getMinValue();
  vpColVector w(v.size());
  for (unsigned int i = 0; i < v.size(); ++i)
    w[i] = std::pow(v[i] / slowest, exponent);
  return w;
}

std::vector<vpFeaturePoint> project_points(const std::vector<vpPoint> &world, const vpHomogeneousMatrix &world_T_camera)
{
  const vpHomogeneousMatrix camera_T_world = world_T_camera.inverse();
  std::vector<vpFeaturePoint> features(world.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    vpPoint p = world[i];
    p.track(camera_T_world);
    vpFeatureBuilder::create(features[i], p);
  }
  return features;
}

ServoController::ServoController(const std::vector<vpFeaturePoint> &desired, vpServo::vpServoType type,
                                 const ServoStepOptions &options)
    : options_(options), task_(desired, type)
{
  if (!(options_.gain > 0 && options_.gain <= 1))
    throw std::invalid_argument("servo step: gain must be in (0, 1], got " + std::to_string(options_.gain));
  if (options_.iterations < 1)
    throw std::invalid_argument("servo step: at least one task evaluation per step, got " +
                                std::to_string(options_.iterations));
  if (!(options_.damping >= 0))
    throw std::invalid_argument("servo step: damping must be >= 0");
}

ServoStep ServoController::step(const RobotModel &model, const RobotState &now, const std::vector<vpPoint> &target,
                                double duration, const std::vector<double> &interaction_depths)
{
  if (!(duration > 0))
    throw std::invalid_argument("servo step: the move needs a duration > 0 s, got " + std::to_string(duration));
  if (target.size() != task_.feature_count())
    throw std::invalid_argument("servo step: " + std::to_string(target.size()) + " target points for " +
                                std::to_string(task_.feature_count()) + " desired features");
  if (!interaction_depths.empty() && interaction_depths.size() != target.size())
    throw std::invalid_argument("servo step: " + std::to_string(interaction_depths.size()) + " depths for " +
                                std::to_string(target.size()) + " points");
  const vpColVector &q = now.configuration.joints;
  const Bounds bounds = step_bounds(model, q, duration);
  const bool bounded = options_.limit == StepLimit::bounded;
  ServoStep out;
  vpColVector total(model.dof(), 0.0);  // the step planned so far (velocity x duration)
  vpMatrix jacobian_now;
  // Only a bounded step stays within the limits the model's motion applies, so only a
  // bounded step is iterated on the model.
  const int evaluations = bounded ? options_.iterations : 1;
  const vpColVector weights = options_.weights.empty() ? vpColVector() : vpColVector(options_.weights);
  RobotState at = now;
  for (int it = 0; it < evaluations; ++it) {
    std::vector<vpFeaturePoint> features = project_points(target, at.world_T_camera);
    if (!all_in_front(features)) {
      if (it == 0)
        throw std::invalid_argument("servo step: a target point is behind the camera");
      break;  // the model left its domain: keep the step planned so far
    }
    for (std::size_t i = 0; i < interaction_depths.size(); ++i)
      features[i].set_Z(interaction_depths[i]);
    task_.update(features, at.cVe, at.eJe);
    const vpColVector e = task_.error();
    const vpMatrix J = task_.task_jacobian();
    if (it == 0) {
      out.error = e;
      jacobian_now = J;
    }
    const vpColVector wanted = -1.0 * (e - (1 - options_.gain) * out.error);
    const vpColVector increment =
        bounded ? bounded_least_squares(J, wanted, weights, options_.damping, bounds.lower - total, bounds.upper - total)
                : damped_least_norm(J, wanted, weights, options_.damping);
    if (!bounded) {
      total = increment;
      break;
    }
    if (increment.frobeniusNorm() < 1e-12)
      break;
    // Within the limits: the model's motion is the increment as asked.
    const RobotConfiguration reached = model.moved(at.configuration, increment / duration, duration).to;
    total = model.velocity_between(now.configuration, reached, duration) * duration;
    if (it + 1 < evaluations)
      at = model.state_at(reached);
  }
  out.requested = total / duration;
  if (!bounded)
    total = limited_afterwards(total, bounds, options_.limit);
  if (options_.joint_limit_avoidance && q.size() == model.dof()) {
    const vpColVector avoid = joint_limit_avoidance(jacobian_now, q, model.limits(), options_.avoidance) * duration;
    total += largest_fraction(total, avoid, bounds) * avoid;
  }
  out.limited = !within(total, Bounds{0.999999 * bounds.lower, 0.999999 * bounds.upper}, 0);
  out.velocity = total / duration;
  return out;
}

}  // namespace vservo
