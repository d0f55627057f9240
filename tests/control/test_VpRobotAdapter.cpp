// The generic vpRobot adapter on ViSP's simulated Viper 850: each command moves the joints by
// exactly velocity x duration (ViSP's integration, vpRobot's saturation), as the Viper's own
// vpViper850 model predicts, and the closed loop tracks with it as the PA10 does.

#include <cmath>
#include <memory>

#include <gtest/gtest.h>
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
    const RobotConfiguration before = actuator.getPosition();
    const RobotMotion predicted = model.moved(before, velocity, 0.047);
    const vpColVector executed = actuator.setVelocity(vpRobot::JOINT_STATE, velocity, 0.047);
    const RobotConfiguration after = actuator.getPosition();
    for (unsigned int i = 0; i < 6; ++i) {
      EXPECT_NEAR(after.joints[i], predicted.to.joints[i], 1e-15) << "joint " << i + 1;
      EXPECT_NEAR(executed[i], predicted.executed[i], 1e-12) << "joint " << i + 1;
    }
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

// `vservo servo --robot viper850` on the smooth motion's first 1.5 s: no frame lost, within the
// Viper's velocity limit, and as close to the marker as the PA10 keeps it.
TEST(VpRobotAdapter, TheClosedLoopTracksOnTheSimulatedViperAsOnThePa10)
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
  options.robot = RobotKind::viper850;
  const LoopRun viper = run_closed_loop(motion, artwork, renderer, *detector, options);
  EXPECT_EQ(viper.summary.robot, "viper850");
  EXPECT_EQ(viper.summary.lost_frames, 0);
  EXPECT_TRUE(viper.summary.tracked);
  EXPECT_LE(viper.summary.max_velocity_ratio, 1 + 1e-9);
  EXPECT_EQ(viper.steps[0].err_max_px, 0) << "the first frame's view is the PA10's";
  for (std::size_t i = 0; i < pa10.exact_targets.size(); ++i)
    EXPECT_LT(cv::norm(viper.exact_targets[i] - pa10.exact_targets[i]), 1e-9) << "the Viper's camera starts where the PA10's is";
  EXPECT_LE(viper.summary.rms_err_px, 1.25 * pa10.summary.rms_err_px + 0.5)
      << "PA10 " << pa10.summary.rms_err_px << " px";
  EXPECT_TRUE(std::isnan(viper.steps[3].q_at_image[6])) << "six joints: q7 is empty";
  EXPECT_FALSE(std::isnan(viper.steps[3].q_at_image[5]));
  std::cout << "smooth motion, first " << motion.world_T_marker.size() << " poses: rms " << viper.summary.rms_err_px
            << " px on the Viper 850, " << pa10.summary.rms_err_px << " px on the PA10\n";
}

}  // namespace
}  // namespace vservo
