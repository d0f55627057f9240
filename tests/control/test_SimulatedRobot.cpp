// SPDX-License-Identifier: GPL-2.0-or-later
// The simulated PA10 as the servo drives it: joint rates integrated within its limits, against
// its forward kinematics; the free camera of make_robot starts where the arm's camera is.

#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/Pa10At.h"
#include <vservo/control/Pa10KinematicModel.h>
#include <vservo/control/RobotKind.h>
#include <vservo/control/SimulatedRobot.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>

namespace vservo {
namespace {

TEST(ServoRobots, Pa10IntegratesItsJointRatesWithinTheLimits)
{
  const auto model = std::make_shared<const Pa10KinematicModel>();
  SimulatedRobot arm(model, pa10_configuration(pa10_start_configuration()));
  const JointVector q0 = pa10_start_configuration();
  const vpColVector qd({0.1, -0.2, 0.3, -0.1, 0.2, -0.3, 0.4});
  arm.setVelocity(vpRobot::JOINT_STATE, qd, 0.5);
  JointVector expected = q0;
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    expected[i] += 0.5 * qd[i];
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    EXPECT_NEAR(arm.getPosition().joints[i], expected[i], 1e-15);
  const vpHomogeneousMatrix fk = world_T_camera(make_pa10_model(), expected);
  const RobotState state = model->state_at(arm.getPosition());
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int c = 0; c < 4; ++c)
      EXPECT_NEAR(state.world_T_camera[r][c], fk[r][c], 1e-12);
  // Twice the slowest joint's limit: the whole request is scaled down to it (vpRobot's saturation).
  const vpColVector too_fast({2 * model->limits().velocity_max[0], 0, 0, 0.1, 0, 0, 0});
  const vpColVector executed = arm.setVelocity(vpRobot::JOINT_STATE, too_fast, 0.1);
  EXPECT_NEAR(executed[0], model->limits().velocity_max[0], 1e-12);
  EXPECT_NEAR(executed[3], 0.05, 1e-12);
  EXPECT_THROW(arm.setVelocity(vpRobot::CAMERA_FRAME, qd, 0.1), std::invalid_argument);
  EXPECT_EQ(make_robot(RobotKind::camera, q0).state().world_T_camera[1][3], Pa10At(q0).camera_pose()[1][3])
      << "the free camera starts where the arm's camera is";
}

}  // namespace
}  // namespace vservo
