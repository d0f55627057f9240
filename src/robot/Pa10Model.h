// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The constant description of the Mitsubishi PA10-7C carrying the camera:
// kinematic chain, camera mount and joint limits. Algorithms on it are free
// functions in Pa10Kinematics.h; nothing here depends on the joint values.

#include <array>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/robot/RobotLimits.h>

namespace vservo {

constexpr int kPa10Joints = 7;

/// Joint angles (rad) or joint rates, joint 1 first.
using JointVector = std::array<double, kPa10Joints>;

struct Pa10Model {
  vpHomogeneousMatrix world_T_base;
  /// Fixed transform from joint i-1's frame (the base for i = 0) to joint i's
  /// frame before its rotation: frame_i = frame_{i-1} * joint_offset[i] * Rz(q_i).
  std::array<vpHomogeneousMatrix, kPa10Joints> joint_offset;
  vpHomogeneousMatrix tool_T_camera;  ///< the tool frame is joint 7's frame
  RobotLimits limits;  ///< kPa10Joints entries each; the velocity limits are symmetric
};

/// The PA10 as simulated by the course (docs/closed_loop.md, "Robot, camera and scene").
Pa10Model make_pa10_model();

/// The start configuration q0 = {0, -0.65, 0, 1.80, 0, 0.42, 0} rad.
JointVector pa10_start_configuration();

}  // namespace vservo
