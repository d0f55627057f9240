// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// What the renderer's and the plate geometry's tests look at: the PA10's camera at its start
// configuration, and marker poses in its view.

#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/sim/Scene.h>

namespace vservo::test {

inline vpHomogeneousMatrix start_camera() { return world_T_camera(make_pa10_model(), pa10_start_configuration()); }

// Marker poses seen from the start camera: the start pose, then tilted, rotated and shifted
// versions of it (in the marker's own frame).
inline std::vector<vpHomogeneousMatrix> test_marker_poses()
{
  const vpHomogeneousMatrix start = marker_start_pose();
  return {start,
          start * pose_from_xyz_rpy({0.0, 0.0, 0.0, deg_to_rad(30), 0.0, 0.0}),
          start * pose_from_xyz_rpy({0.05, -0.03, 0.0, deg_to_rad(-20), deg_to_rad(35), deg_to_rad(10)}),
          start * pose_from_xyz_rpy({0.0, -0.06, 0.05, deg_to_rad(60), deg_to_rad(-20), deg_to_rad(25)})};
}

}  // namespace vservo::test
