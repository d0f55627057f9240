// The free camera: its twist integrated with ViSP's exponential map, without limits.

#include <memory>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>

#include <vservo/control/FreeCamera.h>
#include <vservo/control/Pa10Robot.h>

namespace vservo {
namespace {

TEST(ServoRobots, FreeCameraIntegratesItsTwistWithTheExponentialMap)
{
  const vpHomogeneousMatrix start = Pa10Robot().camera_pose();
  FreeCamera camera(start);
  const vpColVector v({0.1, -0.2, 0.05, 0.3, -0.1, 0.2});
  const std::unique_ptr<ServoRobot> copy = camera.clone();
  camera.set_velocity(v, 0.5);
  const vpHomogeneousMatrix expected = start * vpExponentialMap::direct(v, 0.5);
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int c = 0; c < 4; ++c)
      EXPECT_NEAR(camera.camera_pose()[r][c], expected[r][c], 1e-12);
  EXPECT_EQ(copy->camera_pose()[0][3], start[0][3]) << "a clone moves independently";
  EXPECT_EQ(camera.positions().size(), 0u);
  EXPECT_EQ(camera.servo_type(), vpServo::EYEINHAND_CAMERA);
  // No limits: a fast twist is executed as asked (vpSimulatorCamera alone would cap it at 1 m/s).
  const vpColVector fast({5, 0, 0, 0, 0, 4});
  const vpColVector executed = camera.set_velocity(fast, 0.1);
  EXPECT_EQ(executed[0], 5.0);
}

}  // namespace
}  // namespace vservo
