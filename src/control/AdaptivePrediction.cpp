// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/AdaptivePrediction.h>

#include <optional>

#include <visp3/core/vpExponentialMap.h>

#include <vservo/control/RigidMotion.h>

namespace vservo {
namespace {

double mean_squared_distance(const std::vector<vpPoint> &a, const std::vector<vpPoint> &b)
{
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double dx = a[i].get_oX() - b[i].get_oX(), dy = a[i].get_oY() - b[i].get_oY(),
                 dz = a[i].get_oZ() - b[i].get_oZ();
    sum += dx * dx + dy * dy + dz * dz;
  }
  return a.empty() ? 0 : sum / static_cast<double>(a.size());
}

// Per point, for sets that fix no rotation: sum_j weights[j] * history[j], oldest first.
std::vector<vpPoint> per_point(const std::deque<std::vector<vpPoint>> &history, const std::vector<double> &weights)
{
  const std::size_t first = history.size() - weights.size();
  std::vector<vpPoint> out;
  for (std::size_t i = 0; i < history.back().size(); ++i) {
    double x = 0, y = 0, z = 0;
    for (std::size_t j = 0; j < weights.size(); ++j) {
      const vpPoint &p = history[first + j][i];
      x += weights[j] * p.get_oX();
      y += weights[j] * p.get_oY();
      z += weights[j] * p.get_oZ();
    }
    out.emplace_back(x, y, z);
  }
  return out;
}

std::vector<vpPoint> constant_velocity(const std::deque<std::vector<vpPoint>> &history)
{
  const std::size_t n = history.size();
  if (const std::optional<vpHomogeneousMatrix> last = rigid_motion(history[n - 2], history[n - 1]))
    return moved_by(*last, history[n - 1]);
  return per_point(history, {-1.0, 2.0});
}

std::vector<vpPoint> constant_acceleration(const std::deque<std::vector<vpPoint>> &history)
{
  const std::size_t n = history.size();
  const std::optional<vpHomogeneousMatrix> before = rigid_motion(history[n - 3], history[n - 2]);
  const std::optional<vpHomogeneousMatrix> last = rigid_motion(history[n - 2], history[n - 1]);
  if (!before || !last)
    return per_point(history, {1.0, -3.0, 3.0});
  const vpColVector next_twist = 2.0 * vpExponentialMap::inverse(*last) - vpExponentialMap::inverse(*before);
  return moved_by(vpExponentialMap::direct(next_twist), history[n - 1]);
}

}  // namespace

void AdaptivePrediction::score(const std::vector<vpPoint> &seen)
{
  if (velocity_prediction_.size() != seen.size())
    return;
  const double velocity = mean_squared_distance(seen, velocity_prediction_);
  const double acceleration = mean_squared_distance(seen, acceleration_prediction_);
  const bool jump = history_.size() >= 3 && velocity > kJumpFactor * velocity_error_ + kJumpFloor &&
                    acceleration > kJumpFactor * acceleration_error_ + kJumpFloor;
  since_jump_ = jump ? 0 : since_jump_ + 1;
  velocity_error_ = kErrorMemory * velocity_error_ + (1 - kErrorMemory) * velocity;
  acceleration_error_ = kErrorMemory * acceleration_error_ + (1 - kErrorMemory) * acceleration;
}

std::vector<vpPoint> AdaptivePrediction::predict(const std::vector<vpPoint> &seen)
{
  if (!history_.empty() && history_.back().size() != seen.size())
    forget();
  score(seen);
  history_.push_back(seen);
  if (history_.size() > 3)
    history_.pop_front();
  used_acceleration_ = false;
  if (history_.size() < 2) {
    velocity_prediction_ = acceleration_prediction_ = seen;
    return seen;
  }
  velocity_prediction_ = constant_velocity(history_);
  acceleration_prediction_ = history_.size() == 3 ? constant_acceleration(history_) : velocity_prediction_;
  used_acceleration_ = history_.size() == 3 && since_jump_ >= kJumpHold && acceleration_error_ < velocity_error_;
  return used_acceleration_ ? acceleration_prediction_ : velocity_prediction_;
}

void AdaptivePrediction::forget()
{
  history_.clear();
  velocity_prediction_.clear();
  acceleration_prediction_.clear();
  velocity_error_ = acceleration_error_ = 0;
  since_jump_ = kJumpHold;
  used_acceleration_ = false;
}

}  // namespace vservo
