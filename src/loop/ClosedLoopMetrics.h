#pragma once
// The summary of a closed-loop run, accumulated step by step: worst and RMS true error, lost
// frames, whether the marker stayed tracked, the velocity ratio, the joint-limit margin and the
// mean detection time and delay.

#include <vservo/loop/ClosedLoop.h>

namespace vservo {

class ClosedLoopMetrics {
public:
  /// `run`: the run's description (marker, motion, robot, dt, predict, points, joint-limit
  /// avoidance), kept as given; the figures start empty. A step whose true error exceeds
  /// `lost_px` makes the run untracked.
  ClosedLoopMetrics(const ClosedLoopSummary &run, double lost_px);

  void add(const ClosedLoopStep &step);

  /// The summary over the steps added so far: RMS error sqrt(sum e_k^2 / n), mean detection
  /// time and mean delay tau over the n steps (seconds).
  ClosedLoopSummary summary() const;

private:
  ClosedLoopSummary summary_;
  double lost_px_;
  double sum_squared_error_ = 0;
  double detect_ms_sum_ = 0;
  double tau_sum_s_ = 0;
  int steps_ = 0;
};

}  // namespace vservo
