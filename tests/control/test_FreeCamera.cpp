// SPDX-License-Identifier: GPL-2.0-or-later
// The free camera: its twist integrated with ViSP's exponential map, without limits, and the
// free camera's model planning the same move without moving it.

#include <stdexcept>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>

#include "support/Pa10At.h"
#include <vservo/control/FreeCamera.h>
#include <vservo/control/FreeCameraModel.h>

namespace vservo {
namespace {

TEST(ServoRobots, FreeCameraIntegratesItsTwistWithTheExponentialMap)
{
  const vpHomogeneousMatrix start = Pa10At().camera_pose();
  FreeCamera camera(start);
  const FreeCameraModel model;
  const vpColVector v({0.1, -0.2, 0.05, 0.3, -0.1, 0.2});
  const RobotConfiguration planned = model.moved(free_camera_configuration(start), v, 0.5).to;
  EXPECT_EQ(camera.getPosition().world_T_camera[0][3], start[0][3]) << "planning on the model moves no camera";
  camera.setVelocity(vpRobot::CAMERA_FRAME, v, 0.5);
  const vpHomogeneousMatrix expected = start * vpExponentialMap::direct(v, 0.5);
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int c = 0; c < 4; ++c) {
      EXPECT_NEAR(camera.getPosition().world_T_camera[r][c], expected[r][c], 1e-12);
      EXPECT_EQ(planned.world_T_camera[r][c], camera.getPosition().world_T_camera[r][c])
          << "the model integrates the twist as vpSimulatorCamera does";
    }
  const vpColVector back = model.velocity_between(free_camera_configuration(start), camera.getPosition(), 0.5);
  for (unsigned int i = 0; i < 6; ++i)
    EXPECT_NEAR(back[i], v[i], 1e-12) << "the logarithm of the relative pose";
  EXPECT_EQ(camera.getPosition().joints.size(), 0u);
  EXPECT_EQ(model.servo_type(), vpServo::EYEINHAND_CAMERA);
  EXPECT_THROW(camera.setVelocity(vpRobot::JOINT_STATE, v, 0.1), std::invalid_argument);
  // No limits: a fast twist is executed as asked (vpSimulatorCamera alone would cap it at 1 m/s).
  const vpColVector fast({5, 0, 0, 0, 0, 4});
  const vpColVector executed = camera.setVelocity(vpRobot::CAMERA_FRAME, fast, 0.1);
  EXPECT_EQ(executed[0], 5.0);
}

}  // namespace
}  // namespace vservo
