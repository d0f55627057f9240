// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Closed-loop visual servoing in simulation (`vservo servo`): the servo loop (ServoLoop.h) on
// the rendered scene. The robot's camera sees the rendered marker, the detector finds its
// points, they become vpFeaturePoints, a vpServo task moves the robot.

#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoRobot.h>
#include <vservo/features/MarkerDetector.h>
#include <vservo/features/MarkerGeometry.h>
#include <vservo/loop/ServoLoop.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {

struct ClosedLoopOptions : ServoLoopOptions {
  /// The servoed points (servo_point_indices). Three corners of the square plate lie on the
  /// circle through all four, and the camera's optical centre is close to the cylinder standing
  /// on that circle, where the 3-point task is singular: its weakest direction barely moves the
  /// image (docs/closed_loop.md gives the singular values and the command that prints them).
  /// The fourth point removes that singularity, so it is the default.
  int points = 4;
  JointVector start_q = pa10_start_configuration();  ///< the arm's configuration at step 0 (make_robot)
};

/// Runs the loop over every pose of `motion` on the robot `options.robot` names, its camera
/// where the PA10's is at `options.start_q`. The desired features are the used points as
/// detected in the first frame (q0, first pose) unless `options.desired` gives them; throws
/// when the marker is not found there. The loop's camera must take the renderer's image size.
LoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                        MarkerDetector &detector, const ClosedLoopOptions &options, const LoopObserver &observer = {});

/// The same loop driving `robot` (any actuator with its kinematic model, e.g. a ViSP vpRobot
/// through VpRobotActuator) instead of the one `options.robot` names; `options.robot` still
/// names it in the summary and `options.start_q` is unused.
LoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                        MarkerDetector &detector, ServoRobot &robot, const ClosedLoopOptions &options,
                        const LoopObserver &observer = {});

}  // namespace vservo
