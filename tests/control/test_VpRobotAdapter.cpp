// SPDX-License-Identifier: GPL-2.0-or-later
// The generic vpRobot adapter on ViSP's simulated Viper 850 and Afma6: each command moves the
// joints by exactly velocity x duration (ViSP's integration, vpRobot's saturation), as the
// robot's own ViSP model predicts, and the closed loop tracks with it as the PA10 does.

#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <visp3/robot/vpAfma6.h>
#include <visp3/robot/vpSimulatorAfma6.h>
#include <visp3/robot/vpSimulatorViper850.h>
#include <visp3/robot/vpViper850.h>

#include <vservo/control/RobotKind.h>
#include <vservo/control/SynchronousSimulator.h>
#include <vservo/control/ViSPArmModel.h>
#include <vservo/control/VpRobotActuator.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {
namespace {

// One 0.047 s command: the actuator lands where the model says, with the velocity it says it
// executes. Returns where the arm is then.
RobotConfiguration expect_moved_as_predicted(const RobotModel &model, RobotActuator &actuator,
                                             const vpColVector &velocity)
{
  const RobotMotion predicted = model.moved(actuator.getPosition(), velocity, 0.047);
  const vpColVector executed = actuator.setVelocity(vpRobot::JOINT_STATE, velocity, 0.047);
  const RobotConfiguration after = actuator.getPosition();
  for (unsigned int i = 0; i < 6; ++i) {
    EXPECT_NEAR(after.joints[i], predicted.to.joints[i], 1e-15) << "joint " << i + 1;
    EXPECT_NEAR(executed[i], predicted.executed[i], 1e-12) << "joint " << i + 1;
  }
  return after;
}

TEST(VpRobotAdapter, EachCommandMovesTheSimulatedViperByExactlyItsDuration)
{
  SynchronousSimulator<vpSimulatorViper850> viper;
  VpRobotActuator actuator(viper, viper.timing());
  const ViSPArmModel<vpViper850> model(viper, vpHomogeneousMatrix(), viper.getMaxRotationVelocity());
  EXPECT_EQ(model.dof(), 6u);
  EXPECT_EQ(model.limits().velocity_max[5], 0.7) << "vpRobot's default rotation velocity limit";
  const vpColVector slow({0.1, -0.05, 0.08, 0.2, -0.1, 0.3});
  const vpColVector fast({1.4, 0, 0.2, 0, 0, 0});  // twice the limit on joint 1
  for (const vpColVector &velocity : {slow, slow, fast, vpColVector(6, 0.0)}) {
    const RobotConfiguration after = expect_moved_as_predicted(model, actuator, velocity);
    // The camera pose the model gives there is the simulator's own (vpRobot::REFERENCE_FRAME).
    vpColVector pose;
    viper.getPosition(vpRobot::REFERENCE_FRAME, pose);
    const vpHomogeneousMatrix camera = model.state_at(after).world_T_camera;
    for (unsigned int r = 0; r < 3; ++r)
      EXPECT_NEAR(camera[r][3], pose[r], 1e-12);
  }
  const RobotMotion saturated = model.moved(actuator.getPosition(), fast, 0.047);
  EXPECT_NEAR(saturated.executed[0], 0.7, 1e-15) << "a request above the limit is scaled down as a whole";
  EXPECT_NEAR(saturated.executed[2], 0.1, 1e-15);
  EXPECT_THROW(actuator.setVelocity(vpRobot::CAMERA_FRAME, slow, 0.047), std::invalid_argument);
}

// The Afma6's model has one limit per joint: the translation limit on the prismatic joints, the
// rotation limit on the revolute ones. Within them, and above the rotation limit (which
// vpSimulatorAfma6 applies in joint space to every joint alike), it predicts the simulator
// exactly; a prismatic joint above its translation limit is scaled down by the model, which
// the loop plans with, so the simulator is never asked for more.
TEST(VpRobotAdapter, EachCommandMovesTheSimulatedAfma6ByExactlyItsDuration)
{
  SynchronousSimulator<vpSimulatorAfma6> afma6;
  VpRobotActuator actuator(afma6, afma6.timing());
  vpColVector limits(6);
  for (unsigned int i = 0; i < 6; ++i)
    limits[i] = i < 3 ? afma6.getMaxTranslationVelocity() : afma6.getMaxRotationVelocity();
  const ViSPArmModel<vpAfma6> model(afma6, vpHomogeneousMatrix(), limits);
  afma6.setRobotState(vpRobot::STATE_VELOCITY_CONTROL);
  // Away from joint 5's lower end (0.1 rad below the rest position).
  actuator.setVelocity(vpRobot::JOINT_STATE, vpColVector({0, 0, 0, 0, 0.5, 0}), 0.5);
  const vpColVector slow({0.02, -0.01, 0.015, 0.2, -0.1, 0.3});
  const vpColVector fast_rotation({0.01, 0, 0, 0, 0, 2 * limits[5]});
  for (const vpColVector &velocity : {slow, fast_rotation, vpColVector(6, 0.0)})
    expect_moved_as_predicted(model, actuator, velocity);
  const RobotMotion rotation = model.moved(actuator.getPosition(), fast_rotation, 0.047);
  EXPECT_NEAR(rotation.executed[5], limits[5], 1e-15) << "scaled to the rotation limit";
  EXPECT_NEAR(rotation.executed[0], 0.005, 1e-15) << "the whole command scaled, not one joint";
  const RobotMotion translation = model.moved(actuator.getPosition(), vpColVector({0, 3 * limits[1], 0, 0.1, 0, 0}), 0.047);
  EXPECT_NEAR(translation.executed[1], limits[1], 1e-15) << "scaled to the translation limit";
  EXPECT_NEAR(translation.executed[3], 0.1 / 3, 1e-15);
  EXPECT_THROW(ViSPArmModel<vpAfma6>(afma6, vpHomogeneousMatrix(), vpColVector(5, 1.0)), std::invalid_argument);
}

// `vservo servo --robot viper850|afma6` on the smooth motion's first 1.5 s: no frame lost,
// within the robot's velocity limits, and as close to the marker as the PA10 keeps it.
class SimulatedViSPRobot : public testing::TestWithParam<RobotKind> {};

TEST_P(SimulatedViSPRobot, TheClosedLoopTracksAsOnThePa10)
{
  MarkerMotion motion = load_motion_file(std::string(VSERVO_SOURCE_DIR) + "/data/motions/smooth.txt");
  motion.poses.resize(30);
  motion.world_T_marker.resize(30);
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const auto detector = make_detector("color");
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.tau = 0.003;
  options.robot = RobotKind::pa10;
  const LoopRun pa10 = run_closed_loop(motion, artwork, renderer, *detector, options);
  options.robot = GetParam();
  const LoopRun arm = run_closed_loop(motion, artwork, renderer, *detector, options);
  EXPECT_EQ(arm.summary.robot, robot_kind_name(GetParam()));
  EXPECT_EQ(arm.summary.lost_frames, 0);
  EXPECT_TRUE(arm.summary.tracked);
  EXPECT_LE(arm.summary.max_velocity_ratio, 1 + 1e-9);
  EXPECT_EQ(arm.steps[0].err_max_px, 0) << "the first frame's view is the PA10's";
  for (std::size_t i = 0; i < pa10.exact_targets.size(); ++i)
    EXPECT_LT(cv::norm(arm.exact_targets[i] - pa10.exact_targets[i]), 1e-9) << "the camera starts where the PA10's is";
  EXPECT_LE(arm.summary.rms_err_px, 1.25 * pa10.summary.rms_err_px + 0.5)
      << "PA10 " << pa10.summary.rms_err_px << " px";
  EXPECT_TRUE(std::isnan(arm.steps[3].q_at_image[6])) << "six joints: q7 is empty";
  EXPECT_FALSE(std::isnan(arm.steps[3].q_at_image[5]));
  std::cout << "smooth motion, first " << motion.world_T_marker.size() << " poses: rms " << arm.summary.rms_err_px
            << " px on the " << arm.summary.robot << ", " << pa10.summary.rms_err_px << " px on the PA10\n";
}

INSTANTIATE_TEST_SUITE_P(VpRobotAdapter, SimulatedViSPRobot, testing::Values(RobotKind::viper850, RobotKind::afma6),
                         [](const testing::TestParamInfo<RobotKind> &info) { return robot_kind_name(info.param); });

}  // namespace
}  // namespace vservo
