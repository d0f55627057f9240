// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The "tracking points with the image Jacobian" experiment (`vservo track`): the marker follows
// a motion file, the robot follows the marker with one servo-task step per pose. The servo loop
// (ServoLoop.h) on exact projections instead of detections, with the course's one-step law.

#include <functional>
#include <string>
#include <vector>

#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoController.h>
#include <vservo/features/ServoedPoints.h>
#include <vservo/loop/ServoLoop.h>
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

/// The tracked points (tracked_marker_points) as the loop servoes them, named t1..t<count>.
ServoedPoints tracked_servoed_points(int count);

/// The loop's options for the experiment: the course's law (one vpServo step per pose with
/// gain 1, no prediction, the features' own points, no joint-limit avoidance, no delay) and
/// LostRule::stop.
ServoLoopOptions tracking_loop_options(const TrackingOptions &options);

/// Runs the experiment: the robot at q0, marker at the first pose, targets = the points'
/// pixels there; then for every pose: move the marker, measure, one servo step (vpServo task,
/// pixel error, pseudo-inverse, velocity limits over dt), measure again. Stops after the first
/// step where tracking is lost (that step is recorded with the robot's true pose). Throws when
/// the points are not all in the image at the first pose. `progress`, when given, is called
/// after each step with the number of steps done.
LoopRun run_tracking(const MarkerMotion &motion, const TrackingOptions &options,
                     const std::function<void(std::size_t)> &progress = {});

}  // namespace vservo
