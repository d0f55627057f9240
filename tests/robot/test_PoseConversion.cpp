// SPDX-License-Identifier: GPL-2.0-or-later
// Poses as X Y Z roll pitch yaw: the rotation is Rz Ry Rx, and the conversion round-trips.

#include <gtest/gtest.h>

#include <vservo/robot/PoseConversion.h>

namespace vservo {
namespace {

TEST(PoseConversion, RpyRoundTripsAndFollowsRzRyRx)
{
  const XyzRpy pose{0.1, -0.2, 0.3, 0.4, -0.5, 0.6};
  const vpHomogeneousMatrix M = pose_from_xyz_rpy(pose);
  vpHomogeneousMatrix rz, ry, rx;
  rz.buildFrom(0, 0, 0, 0, 0, 0.4);
  ry.buildFrom(0, 0, 0, 0, -0.5, 0);
  rx.buildFrom(0, 0, 0, 0.6, 0, 0);
  const vpRotationMatrix expected = (rz * ry * rx).getRotationMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(M[r][c], expected[r][c], 1e-12);
  const XyzRpy back = xyz_rpy_from_pose(M);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(back[i], pose[i], 1e-12);
}

}  // namespace
}  // namespace vservo
