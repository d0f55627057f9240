#pragma once
// Inverse kinematics for one servo step: the joint step that takes the camera to a wanted
// pose, by Gauss-Newton iterations on the PA10's forward kinematics.

#include <utility>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "robot/Pa10Model.h"

namespace vservo {

struct CameraPoseStepOptions {
  /// Gauss-Newton iterations; each solves J dq = e for the remaining pose error e. One
  /// iteration is the first-order step; three bring a 0.1 rad step to sub-micrometre error.
  int iterations = 3;
  /// Joint weights of the least-norm solve (weighted_damped_least_norm_solve in ServoLaw.h);
  /// empty = all 1.
  vpColVector weights;
  /// Damping of the 6x7 camera Jacobian's singular values (metres or radians per radian):
  /// only matters at a kinematic singularity.
  double damping = 1e-3;
};

/// dq such that world_T_camera(q + dq) is `world_T_camera_wanted` (the least-norm such step
/// in the weighted joint metric). The error each iteration removes is the wanted pose seen from
/// the current camera (translation and theta-u rotation, camera frame), the frame
/// camera_jacobian_camera works in.
JointVector joint_step_to_camera_pose(const Pa10Model &model, const JointVector &q,
                                      const vpHomogeneousMatrix &world_T_camera_wanted,
                                      const CameraPoseStepOptions &options = {});

/// The remaining pose error of world_T_camera(q) against `world_T_camera_wanted`:
/// (translation [m], rotation angle [rad]).
std::pair<double, double> camera_pose_error(const Pa10Model &model, const JointVector &q,
                                            const vpHomogeneousMatrix &world_T_camera_wanted);

}  // namespace vservo
