// SPDX-License-Identifier: GPL-2.0-or-later
// The planning model and the actuator are two things: the PA10's and the free camera's
// kinematic models against the forward kinematics and ViSP's exponential map, a step planned
// on the model moves nothing, and a planned step executed by the actuator lands where the
// model said (the features of the target exactly where they are wanted).

#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>

#include <vservo/control/FreeCameraModel.h>
#include <vservo/control/Pa10KinematicModel.h>
#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoController.h>
#include <vservo/robot/Pa10Kinematics.h>

namespace vservo {
namespace {

double max_difference(const vpMatrix &a, const vpMatrix &b)
{
  const vpMatrix d = a - b;
  return std::max(d.getMaxValue(), -d.getMinValue());
}

// The worst pixel distance (f = 823 px) between two sets of features.
double worst_px(const std::vector<vpFeaturePoint> &a, const std::vector<vpFeaturePoint> &b)
{
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max({worst, 823 * std::abs(a[i].get_x() - b[i].get_x()), 823 * std::abs(a[i].get_y() - b[i].get_y())});
  return worst;
}

// A model that counts the kinematic states computed on it.
class CountingModel final : public RobotModel {
public:
  explicit CountingModel(std::size_t &count) : count_(count) {}
  vpServo::vpServoType servo_type() const override { return model_.servo_type(); }
  vpRobot::vpControlFrameType velocity_frame() const override { return model_.velocity_frame(); }
  unsigned int dof() const override { return model_.dof(); }
  const RobotLimits &limits() const override { return model_.limits(); }
  RobotState state_at(const RobotConfiguration &c) const override
  {
    ++count_;
    return model_.state_at(c);
  }
  RobotMotion moved(const RobotConfiguration &from, const vpColVector &v, double duration) const override
  {
    return model_.moved(from, v, duration);
  }
  vpColVector velocity_between(const RobotConfiguration &from, const RobotConfiguration &to, double duration) const override
  {
    return model_.velocity_between(from, to, duration);
  }

private:
  Pa10KinematicModel model_;
  std::size_t &count_;
};

// Four points 0.6 m ahead of `world_T_camera`, and the features they show from the camera
// displaced by a small screw (what the step must reach).
std::vector<vpPoint> points_ahead(const vpHomogeneousMatrix &world_T_camera)
{
  std::vector<vpPoint> target;
  for (const auto &[x, y] : {std::pair{0.05, 0.05}, {-0.05, 0.05}, {0.05, -0.05}, {-0.05, -0.05}}) {
    const vpColVector w = world_T_camera * vpColVector({x, y, 0.6, 1.0});
    target.emplace_back(w[0], w[1], w[2]);
  }
  return target;
}

TEST(RobotModel, Pa10StateIsTheForwardKinematicsOfTheConfiguration)
{
  const Pa10KinematicModel model;
  const Pa10Model pa10 = make_pa10_model();
  for (const JointVector &q : {pa10_start_configuration(), JointVector{0.3, -0.4, 0.2, 1.5, -0.3, 0.6, 0.1}}) {
    const RobotState state = model.state_at(pa10_configuration(q));
    EXPECT_LT(max_difference(state.world_T_camera, world_T_camera(pa10, q)), 1e-15);
    EXPECT_LT(max_difference(state.world_T_end_effector, world_T_tool(pa10, q)), 1e-15);
    // cVe eJe is the camera-frame Jacobian of the arm (what vpServo's EYEINHAND_L_cVe_eJe chains).
    EXPECT_LT(max_difference(vpMatrix(state.cVe) * state.eJe, camera_jacobian_camera(pa10, q)), 1e-12);
  }
  EXPECT_THROW(model.state_at(RobotConfiguration{}), std::invalid_argument);
  const RobotConfiguration q0 = pa10_configuration(pa10_start_configuration());
  const vpColVector qd({0.1, -0.2, 0.3, -0.1, 0.2, -0.3, 0.4});
  const RobotMotion motion = model.moved(q0, qd, 0.5);
  for (unsigned int i = 0; i < kPa10Joints; ++i) {
    EXPECT_EQ(motion.to.joints[i], q0.joints[i] + 0.5 * qd[i]);
    EXPECT_NEAR(model.velocity_between(q0, motion.to, 0.5)[i], qd[i], 1e-15);
  }
}

TEST(RobotModel, FreeCameraStateIsItsPoseWithIdentityJacobians)
{
  const FreeCameraModel model;
  const vpHomogeneousMatrix pose(0.1, -0.2, 1.3, 0.2, -0.1, 0.3);
  const RobotState state = model.state_at(free_camera_configuration(pose));
  EXPECT_EQ(max_difference(state.world_T_camera, pose), 0.0);
  vpMatrix identity;
  identity.eye(6);
  EXPECT_EQ(max_difference(state.eJe, identity), 0.0);
  EXPECT_EQ(max_difference(vpMatrix(state.cVe), identity), 0.0);
  EXPECT_EQ(model.dof(), 6u);
  EXPECT_THROW(model.state_at(pa10_configuration(pa10_start_configuration())), std::invalid_argument);
}

// Planning evaluates the task once per planned configuration: the start state (read once per
// image) and one state per further task evaluation; the actuator stays where it was.
TEST(RobotModel, AStepPlansOnTheModelAndComputesOneStatePerTaskEvaluation)
{
  for (const int iterations : {1, 3}) {
    SCOPED_TRACE(iterations);
    std::size_t count = 0;
    const auto model = std::make_shared<const CountingModel>(count);
    ServoRobot robot{model, make_robot(RobotKind::pa10, pa10_start_configuration()).actuator};
    const RobotState now = robot.state();
    const std::vector<vpPoint> target = points_ahead(now.world_T_camera);
    ServoStepOptions options;
    options.iterations = iterations;
    const vpHomogeneousMatrix shifted = now.world_T_camera * vpHomogeneousMatrix(0.01, -0.005, 0, 0, 0, 0.02);
    ServoController controller(project_points(target, shifted), model->servo_type(), options);
    const ServoStep step = controller.step(*model, now, target, 0.05);
    EXPECT_GT(step.velocity.frobeniusNorm(), 0.0);
    EXPECT_EQ(count, static_cast<std::size_t>(iterations));
    EXPECT_EQ(robot.actuator->getPosition().joints[1], pa10_start_configuration()[1]) << "planning moved the arm";
  }
}

// Both robots of `vservo servo`, driven through model and actuator: a step with three task
// evaluations removes a displacement of several pixels, judged by the exact projections from
// where the actuator ended (the PA10's forward kinematics, vpSimulatorCamera's pose).
TEST(RobotModel, APlannedStepExecutedByTheActuatorReachesTheDesiredFeatures)
{
  for (const RobotKind kind : {RobotKind::pa10, RobotKind::camera}) {
    SCOPED_TRACE(robot_kind_name(kind));
    ServoRobot robot = make_robot(kind, pa10_start_configuration());
    const RobotState now = robot.state();
    const std::vector<vpPoint> target = points_ahead(now.world_T_camera);
    const vpHomogeneousMatrix wanted = now.world_T_camera * vpHomogeneousMatrix(0.004, -0.003, 0.005, 0.01, -0.008, 0.012);
    const std::vector<vpFeaturePoint> desired = project_points(target, wanted);
    ServoStepOptions options;
    options.joint_limit_avoidance = false;
    ServoController controller(desired, robot.model->servo_type(), options);
    const ServoStep step = controller.step(*robot.model, now, target, 0.05);
    EXPECT_FALSE(step.limited);
    const vpColVector executed = robot.move(step.velocity, 0.05);
    EXPECT_LT((executed - step.velocity).frobeniusNorm(), 1e-15) << "within the limits: executed as asked";
    const RobotConfiguration reached = robot.actuator->getPosition();
    const vpHomogeneousMatrix camera = kind == RobotKind::pa10
                                           ? world_T_camera(make_pa10_model(), [&] {
                                               JointVector q{};
                                               for (unsigned int i = 0; i < kPa10Joints; ++i)
                                                 q[i] = reached.joints[i];
                                               return q;
                                             }())
                                           : reached.world_T_camera;
    EXPECT_GT(worst_px(project_points(target, now.world_T_camera), desired), 3.0) << "the step had pixels to remove";
    EXPECT_LT(worst_px(project_points(target, camera), desired), 1e-3);
  }
}

}  // namespace
}  // namespace vservo
