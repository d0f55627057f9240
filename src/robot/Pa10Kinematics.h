// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Forward kinematics and the geometric Jacobian of the PA10's camera.

#include <array>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>

#include <vservo/robot/Pa10Model.h>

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

/// blockdiag(R^T, R^T) for a frame's orientation R in the base frame: turns a base-frame
/// Jacobian into that frame's (the S(q) of docs/closed_loop.md for the camera).
vpMatrix base_to_frame_twist_rotation(const vpHomogeneousMatrix &base_T_frame);

/// The same camera-frame Jacobian from frames already computed (forward kinematics once per step).
vpMatrix camera_jacobian_camera(const Pa10Frames &frames);

/// ViSP's eJe: the 6x7 Jacobian of the tool (end-effector) frame, velocity of its origin and
/// angular velocity, both expressed in the tool frame. vpServo's EYEINHAND_L_cVe_eJe chains it
/// with cVe = vpVelocityTwistMatrix(tool_T_camera.inverse()), which equals camera_jacobian_camera.
vpMatrix tool_jacobian_tool(const Pa10Frames &frames);

}  // namespace vservo
