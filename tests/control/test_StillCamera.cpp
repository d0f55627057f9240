// SPDX-License-Identifier: GPL-2.0-or-later
// The dry run's camera (`--robot none`): every twist it is given comes back as executed, the
// camera stays where it was made, and what a camera cannot take is refused as FreeCamera
// refuses it; make_robot puts it where the PA10's camera is.

#include <stdexcept>

#include <gtest/gtest.h>

#include "support/Pa10At.h"
#include <vservo/control/FreeCameraModel.h>
#include <vservo/control/RobotKind.h>
#include <vservo/control/StillCamera.h>

namespace vservo {
namespace {

void expect_same_pose(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int c = 0; c < 4; ++c)
      EXPECT_EQ(a[r][c], b[r][c]) << r << ", " << c;
}

TEST(ServoRobots, StillCameraReportsEveryTwistExecutedAndStays)
{
  const vpHomogeneousMatrix start = Pa10At().camera_pose();
  StillCamera camera(start);
  const vpColVector v({0.1, -0.2, 0.05, 0.3, -0.1, 0.2});
  const vpColVector executed = camera.setVelocity(vpRobot::CAMERA_FRAME, v, 0.5);
  for (unsigned int i = 0; i < 6; ++i)
    EXPECT_EQ(executed[i], v[i]);
  expect_same_pose(camera.getPosition().world_T_camera, start);
  EXPECT_EQ(camera.getPosition().joints.size(), 0u);
  EXPECT_THROW(camera.setVelocity(vpRobot::JOINT_STATE, v, 0.1), std::invalid_argument);
  EXPECT_THROW(camera.setVelocity(vpRobot::CAMERA_FRAME, vpColVector(7, 0.0), 0.1), std::invalid_argument);
  EXPECT_THROW(camera.setVelocity(vpRobot::CAMERA_FRAME, v, 0.0), std::invalid_argument);

  ServoRobot none = make_robot(RobotKind::none, pa10_start_configuration());
  expect_same_pose(none.state().world_T_camera, make_robot(RobotKind::pa10, pa10_start_configuration()).state().world_T_camera);
  EXPECT_EQ(none.model->servo_type(), vpServo::EYEINHAND_CAMERA);
  none.move(v, 0.5);
  expect_same_pose(none.state().world_T_camera, make_robot(RobotKind::pa10, pa10_start_configuration()).state().world_T_camera);
}

}  // namespace
}  // namespace vservo
