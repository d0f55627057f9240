// The PA10 as the servo drives it: joint rates integrated within its limits, against its forward
// kinematics; and compute, then get: its kinematic state (forward kinematics and the tool
// Jacobian) is computed once per joint update, and a servo step plus the move computes it once
// per planned joint update and once for the move, however often the poses and the Jacobian are read.

#include <memory>

#include <gtest/gtest.h>

#include <vservo/control/Pa10Robot.h>
#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoController.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>

namespace vservo {
namespace {

// A ServoRobot that forwards to a Pa10Robot and adds the kinematic updates of it and of every
// clone made from it (the controller plans on clones) into one shared count.
class CountingRobot final : public ServoRobot {
public:
  CountingRobot(const Pa10Robot &robot, std::shared_ptr<std::size_t> updates)
      : robot_(robot), updates_(std::move(updates)), counted_(robot.kinematics_updates())
  {
  }
  ~CountingRobot() override { add_new_updates(); }
  CountingRobot(const CountingRobot &) = delete;
  CountingRobot &operator=(const CountingRobot &) = delete;

  std::unique_ptr<ServoRobot> clone() const override { return std::make_unique<CountingRobot>(robot_, updates_); }
  vpServo::vpServoType servo_type() const override { return robot_.servo_type(); }
  unsigned int dof() const override { return robot_.dof(); }
  vpHomogeneousMatrix camera_pose() const override { return robot_.camera_pose(); }
  vpHomogeneousMatrix end_effector_pose() const override { return robot_.end_effector_pose(); }
  vpVelocityTwistMatrix cVe() const override { return robot_.cVe(); }
  vpMatrix eJe() const override { return robot_.eJe(); }
  const RobotLimits &limits() const override { return robot_.limits(); }
  vpColVector positions() const override { return robot_.positions(); }
  vpColVector set_velocity(const vpColVector &velocity, double duration) override
  {
    const vpColVector executed = robot_.set_velocity(velocity, duration);
    add_new_updates();
    return executed;
  }
  vpColVector velocity_to(const ServoRobot &other, double duration) const override
  {
    return (other.positions() - positions()) / duration;
  }

private:
  void add_new_updates()
  {
    *updates_ += robot_.kinematics_updates() - counted_;
    counted_ = robot_.kinematics_updates();
  }

  Pa10Robot robot_;
  std::shared_ptr<std::size_t> updates_;
  std::size_t counted_;
};

TEST(KinematicState, ComputedOnceAtConstructionAndOncePerJointUpdate)
{
  Pa10Robot robot;
  EXPECT_EQ(robot.kinematics_updates(), 1u);
  for (int k = 0; k < 5; ++k) {
    robot.camera_pose();
    robot.end_effector_pose();
    robot.eJe();
    robot.positions();
  }
  EXPECT_EQ(robot.kinematics_updates(), 1u) << "a query recomputed the kinematics";
  robot.set_velocity(vpColVector(kPa10Joints, 0.1), 0.05);
  EXPECT_EQ(robot.kinematics_updates(), 2u);
  // What is read is the state of the new q: forward kinematics and the Jacobian of it.
  const Pa10Frames frames = forward_kinematics(robot.model(), robot.q());
  EXPECT_LT((vpMatrix(robot.camera_pose()) - vpMatrix(robot.model().world_T_base * frames.base_T_camera)).frobeniusNorm(),
            1e-15);
  EXPECT_LT((robot.eJe() - tool_jacobian_tool(frames)).frobeniusNorm(), 1e-15);
}

TEST(KinematicState, OneLoopStepComputesItOncePerPlannedUpdateAndOnceForTheMove)
{
  for (const int iterations : {1, 3}) {
    SCOPED_TRACE(iterations);
    const auto updates = std::make_shared<std::size_t>(0);
    CountingRobot robot(Pa10Robot(), updates);
    // Points 0.6 m ahead of the start camera, to be moved in the image by a few pixels.
    const vpHomogeneousMatrix world_T_camera = robot.camera_pose();
    std::vector<vpPoint> target;
    for (const auto &[x, y] : {std::pair{0.05, 0.05}, {-0.05, 0.05}, {0.05, -0.05}, {-0.05, -0.05}}) {
      const vpColVector w = world_T_camera * vpColVector({x, y, 0.6, 1.0});
      target.emplace_back(w[0], w[1], w[2]);
    }
    ServoStepOptions options;
    options.iterations = iterations;
    ServoController controller(project_points(target, world_T_camera), robot.servo_type(), options);
    const vpHomogeneousMatrix shift(0.01, -0.005, 0, 0, 0, 0.02);
    std::vector<vpPoint> moved;
    for (const vpPoint &p : target) {
      const vpColVector w = world_T_camera * shift * world_T_camera.inverse() *
                            vpColVector({p.get_oX(), p.get_oY(), p.get_oZ(), 1.0});
      moved.emplace_back(w[0], w[1], w[2]);
    }
    // One step of the closed loop: read the pose, plan, move.
    robot.camera_pose();
    robot.positions();
    const ServoStep step = controller.step(robot, moved, 0.05);
    EXPECT_GT(step.velocity.frobeniusNorm(), 0.0);
    robot.set_velocity(step.velocity, 0.05);
    EXPECT_EQ(*updates, static_cast<std::size_t>(iterations) + 1);
  }
}

TEST(ServoRobots, Pa10IntegratesItsJointRatesWithinTheLimits)
{
  Pa10Robot arm;
  const JointVector q0 = arm.q();
  const vpColVector qd({0.1, -0.2, 0.3, -0.1, 0.2, -0.3, 0.4});
  arm.set_velocity(qd, 0.5);
  JointVector expected = q0;
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    expected[i] += 0.5 * qd[i];
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    EXPECT_NEAR(arm.q()[i], expected[i], 1e-15);
  const vpHomogeneousMatrix fk = world_T_camera(make_pa10_model(), expected);
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int c = 0; c < 4; ++c)
      EXPECT_NEAR(arm.camera_pose()[r][c], fk[r][c], 1e-12);
  // Twice the slowest joint's limit: the whole request is scaled down to it (vpRobot's saturation).
  const vpColVector too_fast({2 * arm.limits().velocity_max[0], 0, 0, 0.1, 0, 0, 0});
  const vpColVector executed = arm.set_velocity(too_fast, 0.1);
  EXPECT_NEAR(executed[0], arm.limits().velocity_max[0], 1e-12);
  EXPECT_NEAR(executed[3], 0.05, 1e-12);
  EXPECT_EQ(make_robot(RobotKind::camera, q0)->camera_pose()[1][3], Pa10Robot(q0).camera_pose()[1][3])
      << "the free camera starts where the arm's camera is";
}

}  // namespace
}  // namespace vservo
