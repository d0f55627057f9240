#pragma once
// The "tracking points with the image Jacobian" experiment: the marker follows a motion
// file, the robot follows the marker with one servo-task step per pose (exact projections
// instead of detections).

#include <functional>
#include <string>
#include <vector>

#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoController.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/MotionFile.h>

namespace vservo {

struct TrackingOptions {
  /// The camera on the robot (check_pinhole_camera: not set, 0 x 0, is refused; course_camera()
  /// is the course's): the points' pixels and the image they must stay in.
  CameraModel camera;
  int points = 1;          ///< 1, 2 or 3 tracked points (tracked_marker_points)
  double dt = 1.0;         ///< seconds per pose
  double z = 0.5;          ///< depth used by the image Jacobian (metres)
  bool true_depth = false; ///< use each point's true depth instead of `z`
  RobotKind robot = RobotKind::pa10;
  StepLimit limit = StepLimit::scale;
  /// Singular values of the image-to-robot Jacobian (pixel units) below this are damped (px/rad).
  double damping = 1.0;
  double lost_px = 200;    ///< tracking counts as lost when a point's error exceeds this
};

struct TrackingStep {
  int step = 0;
  double t = 0;
  /// After the move (before it when the step stopped the run). Not a number for the free
  /// camera, which has no joints.
  JointVector q{};
  XyzRpy tool{};            ///< tool pose in world (the camera's for the free camera)
  XyzRpy camera{};          ///< camera pose in world
  double err_max_px = 0;    ///< worst point's distance to its target, marker moved, robot not yet
  double err_after_max_px = 0;  ///< the same after the robot's move
  double vel_ratio_max = 0; ///< of the requested step, before limiting (0 for the free camera)
  bool saturated = false;
  bool in_front = true;     ///< every point in front of the camera before the move (errors defined)
  bool lost = false;        ///< see TrackingSummary::tracked
};

struct TrackingSummary {
  std::string motion;
  std::string robot;
  int points = 0;
  double dt = 0;
  double max_err_px = 0;
  double rms_err_px = 0;
  double max_err_after_px = 0;
  int saturated_steps = 0;
  /// False when tracking was lost at some step: a point was behind the camera, a tracked
  /// point's error before the move exceeded TrackingOptions::lost_px, or after the move a point
  /// was still outside the camera's image. A point that leaves the image only until the robot's
  /// next move does not count: the marker moves first and the robot answers in the same step.
  bool tracked = true;
  std::string lost_reason;  ///< why and at which pose, when not tracked
};

struct TrackingRun {
  std::vector<TrackingStep> steps;
  TrackingSummary summary;
  /// The targets in pixels: the tracked points' exact projections at the first pose, in the
  /// order of tracked_marker_points.
  std::vector<cv::Point2d> targets;
};

/// The names of the tracked points in targets.csv: t1..t<count>.
std::vector<std::string> tracked_point_names(int count);

/// Runs the experiment: the robot at q0, marker at the first pose, targets = the points'
/// pixels there; then for every pose: move the marker, measure, one servo step (vpServo task,
/// pixel error, pseudo-inverse, velocity limits over dt), measure again. Stops after the first
/// step where tracking is lost (that step is recorded with the robot's true pose). `progress`,
/// when given, is called after each step with the number of steps done.
TrackingRun run_tracking(const MarkerMotion &motion, const TrackingOptions &options,
                         const std::function<void(std::size_t)> &progress = {});

}  // namespace vservo
