// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/robot/PoseConversion.h>

#include <cmath>

#include <visp3/core/vpRzyxVector.h>

namespace vservo {

vpRotationMatrix rotation_from_rpy(double roll, double pitch, double yaw)
{
  // vpRzyxVector(phi, theta, psi) is exactly Rz(phi) * Ry(theta) * Rx(psi).
  return vpRotationMatrix(vpRzyxVector(roll, pitch, yaw));
}

vpHomogeneousMatrix pose_from_xyz_rpy(const XyzRpy &pose)
{
  return vpHomogeneousMatrix(vpTranslationVector(pose[0], pose[1], pose[2]),
                             rotation_from_rpy(pose[3], pose[4], pose[5]));
}

XyzRpy xyz_rpy_from_pose(const vpHomogeneousMatrix &pose)
{
  const vpRzyxVector rpy(pose.getRotationMatrix());
  return {pose[0][3], pose[1][3], pose[2][3], rpy[0], rpy[1], rpy[2]};
}

double deg_to_rad(double degrees) { return degrees * M_PI / 180.0; }

}  // namespace vservo
