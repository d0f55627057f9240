// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The summary of a servo-loop run, accumulated step by step: worst and RMS true error, lost
// frames, whether the marker stayed tracked (LostRule), saturated steps, the velocity ratio, the
// joint-limit margin and the mean detection time and delay.

#include <string>

#include <vservo/loop/ServoLoop.h>

namespace vservo {

/// The first steps of a run that LoopSummary::rms_err_px_after_settling leaves out.
inline constexpr int kSettlingSteps = 5;

class LoopMetrics {
public:
  /// `run`: the run's description (marker, motion, robot, dt, predict, points, joint-limit
  /// avoidance), kept as given; the figures start empty. Under LostRule::watch a step whose true
  /// error exceeds `lost_px`, that did not find the marker or saw a point outside the image makes
  /// the run untracked; under LostRule::stop only lose() does.
  LoopMetrics(const LoopSummary &run, double lost_px, LostRule rule);

  void add(const LoopStep &step);

  /// LostRule::stop: the run is lost, for `reason` (the first reason given is kept).
  void lose(const std::string &reason);

  /// The summary over the steps added so far: RMS error sqrt(sum e_k^2 / n) over the n steps
  /// whose error counts (every step under LostRule::watch, those with every point in front under
  /// LostRule::stop), the same over those of them after the first kSettlingSteps, mean detection time and mean delay tau over all steps (seconds). Without
  /// truth (an error not a number) the error figures are not a number.
  LoopSummary summary() const;

private:
  LoopSummary summary_;
  double lost_px_;
  LostRule rule_;
  bool without_truth_ = false;
  double sum_squared_error_ = 0;
  int measured_ = 0;
  double sum_squared_error_settled_ = 0;
  int measured_settled_ = 0;
  double detect_ms_sum_ = 0;
  double tau_sum_s_ = 0;
  int steps_ = 0;
};

}  // namespace vservo
