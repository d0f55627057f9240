#pragma once
// The "tracking points with the image Jacobian" experiment: the marker follows a motion
// file, the arm follows the marker with one image-Jacobian step per pose.

#include <functional>
#include <string>
#include <vector>

#include "robot/Pa10Model.h"
#include "robot/PoseConversion.h"
#include "robot/VelocityLimit.h"
#include "sim/MotionFile.h"

namespace vservo {

struct TrackingOptions {
  int points = 1;          ///< 1, 2 or 3 tracked points (tracked_marker_points)
  double dt = 1.0;         ///< seconds per pose
  double z = 0.5;          ///< depth used by the image Jacobian (metres)
  bool true_depth = false; ///< use each point's true depth instead of `z`
  LimitMode limit = LimitMode::scale;
  double damping = 1.0;    ///< singular-value damping of the servo law (px/rad), see ServoLaw.h
  double lost_px = 200;    ///< tracking counts as lost when a point's error exceeds this
};

struct TrackingStep {
  int step = 0;
  double t = 0;
  JointVector q{};          ///< after the move
  XyzRpy tool{};            ///< tool pose in world after the move
  XyzRpy camera{};          ///< camera pose in world after the move
  double err_max_px = 0;    ///< worst point's distance to its target, marker moved, robot not yet
  double err_after_max_px = 0;  ///< the same after the robot's move
  double vel_ratio_max = 0; ///< of the requested step, before limiting
  bool saturated = false;
  bool in_front = true;     ///< every point in front of the camera before the move (errors defined)
  bool lost = false;        ///< see TrackingSummary::tracked
};

struct TrackingSummary {
  std::string motion;
  int points = 0;
  double dt = 0;
  double max_err_px = 0;
  double rms_err_px = 0;
  double max_err_after_px = 0;
  int saturated_steps = 0;
  /// False when tracking was lost at some step: a tracked point's error before the move
  /// exceeded TrackingOptions::lost_px, or after the move a point was still outside the
  /// 1024x768 image (the camera would no longer see it), or a point was behind the camera.
  /// A point that leaves the image only until the arm's next move does not count: the
  /// marker moves first and the arm answers in the same step.
  bool tracked = true;
};

struct TrackingRun {
  std::vector<TrackingStep> steps;
  TrackingSummary summary;
};

/// Runs the experiment: q = q0, marker at the first pose, targets = the points' pixels
/// there; then for every pose: move the marker, measure, step the arm, measure again.
/// Stops after the first step where tracking is lost (that step is recorded). `progress`, when
/// given, is called after each step with the number of steps done.
TrackingRun run_tracking(const MarkerMotion &motion, const TrackingOptions &options,
                         const std::function<void(std::size_t)> &progress = {});

}  // namespace vservo
