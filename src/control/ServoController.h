// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// One servo step: from where the servoed points will be (world frame) to the robot velocity
// that brings them to their desired image positions by the end of the move.
//
// The step is planned on the robot's kinematic model: the vpServo task is evaluated at the
// current state, the bounded least-squares step is taken on the model, and the task is
// evaluated again where the model's configuration ended up (Gauss-Newton iterations of the
// task, "virtual visual servoing"); the command is the constant velocity that takes the robot
// to that configuration. One iteration is one classical IBVS step; a few make it exact for the model, so a
// step with gain 1 removes the whole error even when it is tens of pixels.

#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpPoint.h>
#include <visp3/visual_features/vpFeaturePoint.h>

#include <vservo/control/JointLimitAvoidance.h>
#include <vservo/control/PointServoTask.h>
#include <vservo/control/RobotModel.h>

namespace vservo {

/// bounded: the least-squares step within the velocity and position limits (a weakly seen
/// direction that would need more than the limits allow is given up first), planned with
/// ServoStepOptions::iterations task evaluations. scale: one classical IBVS step (one task
/// evaluation), shrunk as a whole until every degree of freedom is within its limits
/// (vpRobot's saturation). clamp: the same step with each degree of freedom clipped on its own.
enum class StepLimit { bounded, scale, clamp };

std::vector<std::string> step_limit_names();  ///< "bounded", "scale", "clamp"
StepLimit parse_step_limit(const std::string &name);

struct ServoStepOptions {
  /// Fraction of the feature error the step removes (vpServo's lambda times the move time).
  double gain = 1.0;
  /// Task evaluations per step (StepLimit::bounded); 1 = one vpServo step (the course's formula).
  int iterations = 3;
  /// Singular values of the (weighted) task Jacobian below this are damped (see
  /// BoundedLeastSquares.h); normalised image units per unit of robot motion.
  double damping = 0;
  /// The step has the least sum (v_i / w_i)^2 among equally good ones; empty = all 1. A
  /// std::vector: ViSP 3.5 copies an empty vpColVector with memcpy from a null pointer, which
  /// the sanitizer build rejects, and these options are copied before the weights are known.
  std::vector<double> weights;
  StepLimit limit = StepLimit::bounded;
  bool joint_limit_avoidance = true;
  JointLimitAvoidanceOptions avoidance;
};

struct ServoStep {
  vpColVector velocity;      ///< the command for the move, within the robot's limits
  /// Before the limits were applied afterwards (StepLimit::scale or clamp; = velocity when bounded).
  vpColVector requested;
  vpColVector error;         ///< s - s* of the target seen from the robot's current pose
  bool limited = false;      ///< a velocity or position limit shaped the step
};

/// Velocity weights w_i = (velocity_max_i / min_j velocity_max_j)^exponent, or empty (all 1)
/// when a limit is unbounded.
vpColVector velocity_limit_weights(const RobotLimits &limits, double exponent);

class ServoController {
public:
  /// `desired`: the features to hold (the first image's); `type` the robot's vpServo type.
  ServoController(const std::vector<vpFeaturePoint> &desired, vpServo::vpServoType type,
                  const ServoStepOptions &options);

  /// The velocity that brings `target` (the servoed points in the world frame, in the order
  /// of the desired features, where they will be at the end of the move) to the desired
  /// features when the robot of `model`, now in state `now`, applies it for `duration` seconds. `interaction_depths` are the
  /// depths Z the interaction matrix is evaluated with, one per point (the image Jacobian's
  /// assumed depth); empty = each point's depth in the target itself.
  ServoStep step(const RobotModel &model, const RobotState &now, const std::vector<vpPoint> &target, double duration,
                 const std::vector<double> &interaction_depths = {});

  const ServoStepOptions &options() const { return options_; }

private:
  ServoStepOptions options_;
  PointServoTask task_;
};

/// The features of world-frame points seen from `world_T_camera` (normalised x, y and depth Z).
std::vector<vpFeaturePoint> project_points(const std::vector<vpPoint> &world, const vpHomogeneousMatrix &world_T_camera);

}  // namespace vservo
