#pragma once
// Forward kinematics and the geometric Jacobian of the PA10's camera.

#include <array>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>

#include "robot/Pa10Model.h"

namespace vservo {

struct Pa10Frames {
  std::array<vpHomogeneousMatrix, kPa10Joints> base_T_joint;  ///< after each joint's rotation
  vpHomogeneousMatrix base_T_tool;
  vpHomogeneousMatrix base_T_camera;
};

Pa10Frames forward_kinematics(const Pa10Model &model, const JointVector &q);

vpHomogeneousMatrix world_T_tool(const Pa10Model &model, const JointVector &q);
vpHomogeneousMatrix world_T_camera(const Pa10Model &model, const JointVector &q);

/// 6x7 geometric Jacobian of the camera frame expressed in the base frame:
/// [v; w] = J q_dot with v the camera origin's linear velocity, w the angular velocity.
vpMatrix camera_jacobian_base(const Pa10Model &model, const JointVector &q);

/// The same Jacobian expressed in the camera frame: blockdiag(R^T, R^T) * J_base,
/// R = base_R_camera. This is what an image Jacobian multiplies.
vpMatrix camera_jacobian_camera(const Pa10Model &model, const JointVector &q);

/// blockdiag(R^T, R^T) for the camera orientation R in the base frame (the S(q) of the README).
vpMatrix base_to_camera_twist_rotation(const vpHomogeneousMatrix &base_T_camera);

}  // namespace vservo
