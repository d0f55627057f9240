// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Conversions between homogeneous matrices and the project's pose notation
// `x y z roll pitch yaw`, where RPY(r, p, y) means R = Rz(r) * Ry(p) * Rx(y).

#include <array>

#include <visp3/core/vpHomogeneousMatrix.h>

namespace vservo {

/// Position (metres) and RPY angles (radians): x, y, z, roll, pitch, yaw.
using XyzRpy = std::array<double, 6>;

vpRotationMatrix rotation_from_rpy(double roll, double pitch, double yaw);
vpHomogeneousMatrix pose_from_xyz_rpy(const XyzRpy &pose);
XyzRpy xyz_rpy_from_pose(const vpHomogeneousMatrix &pose);

double deg_to_rad(double degrees);

}  // namespace vservo
