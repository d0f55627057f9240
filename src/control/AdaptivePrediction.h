// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// `--predict adaptive`: where the servoed points will be one image period ahead, adapting to
// the motion as it goes. Two extrapolations of the point set's rigid motion run side by side:
// constant velocity (the last motion repeated, as `pose` does) and constant acceleration (the
// last motion's twist changed again by its last change, exp(2 log M_k - log M_k-1)). Each image
// scores the two predictions made for it; the next prediction is the model whose recent error
// is smaller. A jump (an image both models missed by far more than their recent errors) leaves
// the acceleration model's history straddling it, so constant velocity is used for the next
// kJumpHold images. Smooth motions are then predicted to their third derivative, piecewise
// constant-velocity ones as well as by constant velocity, and a noisy, slow motion by the model
// that amplifies the noise less.

#include <deque>
#include <vector>

#include <visp3/core/vpPoint.h>

namespace vservo {

class AdaptivePrediction {
public:
  /// Memory of the recent errors: each image's squared error weighs (1 - kErrorMemory).
  static constexpr double kErrorMemory = 0.6;
  /// An image whose squared errors exceed this many times both recent errors is a jump
  /// (3 sigma of the errors' spread).
  static constexpr double kJumpFactor = 9.0;
  /// ... and by more than this (m^2, a micrometre's square): rounding is no jump.
  static constexpr double kJumpFloor = 1e-12;
  /// Images after a jump on constant velocity only.
  static constexpr int kJumpHold = 2;

  /// The points (world frame, a fixed order) expected one image period after `seen`. The first
  /// call, and the first after forget(), returns `seen`; the second repeats the last motion.
  std::vector<vpPoint> predict(const std::vector<vpPoint> &seen);

  /// Drops the history and the scores (the marker was lost).
  void forget();

  /// Whether the last prediction was the constant-acceleration one (for tests and logs).
  bool used_acceleration() const { return used_acceleration_; }

private:
  void score(const std::vector<vpPoint> &seen);

  std::deque<std::vector<vpPoint>> history_;  ///< up to three sets, the newest last
  std::vector<vpPoint> velocity_prediction_, acceleration_prediction_;  ///< made for `seen`
  double velocity_error_ = 0, acceleration_error_ = 0;  ///< recent mean squared errors, m^2
  int since_jump_ = kJumpHold;
  bool used_acceleration_ = false;
};

}  // namespace vservo
