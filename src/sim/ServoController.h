#pragma once
// The closed loop's control law for one frame: from the detected points (or none) to the
// joint step the arm executes during dt - tau. It is separate from rendering and detection
// so the same law can be driven by any measurement (the soak test feeds it noisy exact
// projections for 100,000 steps).

#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpColVector.h>

#include "robot/Pa10Model.h"
#include "sim/ClosedLoop.h"

namespace vservo {

struct ServoCommand {
  JointVector dq{};        ///< joint step over dt - tau, within every limit
  bool saturated = false;  ///< the requested step had to be limited
};

class ServoController {
public:
  /// `targets` are the used points' wanted pixel positions (the first frame's detections).
  ServoController(const ClosedLoopOptions &options, std::vector<cv::Point2d> targets);

  /// The step for the arm at `q` given this frame's detected points (same order as the
  /// targets). With the marker found: the damped image-Jacobian step toward the targets, plus
  /// the feed-forward of the marker's own image motion and the null-space joint-limit
  /// gradient when enabled. Not found: the last step, shrunk by lost_decay (no jump).
  ServoCommand found(const JointVector &q, const std::vector<cv::Point2d> &detected);
  ServoCommand lost(const JointVector &q);

private:
  ServoCommand limited(const JointVector &q, const JointVector &dq);

  ClosedLoopOptions options_;
  Pa10Model model_;
  std::vector<cv::Point2d> targets_;
  double move_time_;
  // For the feed-forward: the previous frame's detected points and the image motion its step
  // was predicted to cause (Z dq), valid only after a frame with the marker found.
  std::vector<cv::Point2d> previous_points_;
  vpColVector previous_arm_motion_;
  JointVector last_dq_{};
};

}  // namespace vservo
