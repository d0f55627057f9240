// The pieces of the servo step: the bounded least-squares solve (against an exhaustive search
// over active sets), joint-limit avoidance in activation zones (a property test), the target
// prediction (exact on constant-velocity motions) and the two robots (against ViSP's
// exponential map and the arm's forward kinematics).

#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>

#include <vservo/control/BoundedLeastSquares.h>
#include <vservo/control/FreeCamera.h>
#include <vservo/control/FreeCameraModel.h>
#include <vservo/control/JointLimitAvoidance.h>
#include <vservo/control/Pa10KinematicModel.h>
#include <vservo/control/SimulatedRobot.h>
#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoController.h>
#include <vservo/control/TargetPrediction.h>
#include <vservo/robot/Pa10Kinematics.h>

#include "Pa10At.h"

namespace vservo {
namespace {

vpMatrix random_matrix(std::mt19937 &rng, unsigned int rows, unsigned int cols)
{
  std::normal_distribution<double> normal(0, 1);
  vpMatrix A(rows, cols);
  for (unsigned int r = 0; r < rows; ++r)
    for (unsigned int c = 0; c < cols; ++c)
      A[r][c] = normal(rng);
  return A;
}

vpColVector random_vector(std::mt19937 &rng, unsigned int n, double scale = 1)
{
  std::normal_distribution<double> normal(0, scale);
  vpColVector v(n);
  for (unsigned int i = 0; i < n; ++i)
    v[i] = normal(rng);
  return v;
}

double objective(const vpMatrix &J, const vpColVector &x, const vpColVector &r) { return (J * x - r).sumSquare(); }

// The exact optimum by brute force: every assignment of each unknown to free, lower or upper;
// the free ones solved by least squares; the best feasible one kept.
double brute_force_optimum(const vpMatrix &J, const vpColVector &r, const vpColVector &lower, const vpColVector &upper)
{
  const unsigned int n = J.getCols();
  double best = std::numeric_limits<double>::infinity();
  int patterns = 1;
  for (unsigned int i = 0; i < n; ++i)
    patterns *= 3;
  for (int p = 0; p < patterns; ++p) {
    vpColVector x(n, 0.0);
    std::vector<unsigned int> free;
    int code = p;
    for (unsigned int i = 0; i < n; ++i, code /= 3) {
      if (code % 3 == 0)
        free.push_back(i);
      else
        x[i] = code % 3 == 1 ? lower[i] : upper[i];
    }
    vpColVector rhs = r - J * x;
    vpMatrix Jf(J.getRows(), static_cast<unsigned int>(free.size()));
    for (unsigned int c = 0; c < free.size(); ++c)
      for (unsigned int row = 0; row < J.getRows(); ++row)
        Jf[row][c] = J[row][free[c]];
    if (!free.empty()) {
      const vpColVector xf = Jf.pseudoInverse() * rhs;
      for (unsigned int c = 0; c < free.size(); ++c)
        x[free[c]] = xf[c];
    }
    bool feasible = true;
    for (unsigned int i = 0; i < n; ++i)
      feasible = feasible && x[i] >= lower[i] - 1e-12 && x[i] <= upper[i] + 1e-12;
    if (feasible)
      best = std::min(best, objective(J, x, r));
  }
  return best;
}

TEST(BoundedLeastSquares, FindsTheBoxConstrainedOptimum)
{
  std::mt19937 rng(11);
  int active = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const unsigned int rows = 2 + trial % 5, cols = 1 + trial % 5;
    const vpMatrix J = random_matrix(rng, rows, cols);
    const vpColVector r = random_vector(rng, rows, 2.0);
    vpColVector lower(cols), upper(cols);
    std::uniform_real_distribution<double> bound(0.05, 1.0);
    for (unsigned int i = 0; i < cols; ++i) {
      lower[i] = -bound(rng);
      upper[i] = bound(rng);
    }
    const vpColVector x = bounded_least_squares(J, r, {}, 0, lower, upper);
    for (unsigned int i = 0; i < cols; ++i) {
      ASSERT_GE(x[i], lower[i] - 1e-12) << "trial " << trial;
      ASSERT_LE(x[i], upper[i] + 1e-12) << "trial " << trial;
      active += std::abs(x[i] - lower[i]) < 1e-12 || std::abs(x[i] - upper[i]) < 1e-12;
    }
    EXPECT_NEAR(objective(J, x, r), brute_force_optimum(J, r, lower, upper), 1e-9) << "trial " << trial;
  }
  EXPECT_GT(active, 100) << "the trials should have active bounds";
}

TEST(BoundedLeastSquares, IsTheWeightedLeastNormSolutionWhenNoBoundActs)
{
  std::mt19937 rng(3);
  const vpMatrix J = random_matrix(rng, 6, 7);
  const vpColVector r = random_vector(rng, 6, 0.01);
  const vpColVector weights({1, 2, 0.5, 3, 1, 4, 2});
  const vpColVector inf(7, std::numeric_limits<double>::infinity());
  const vpColVector x = bounded_least_squares(J, r, weights, 0, -1.0 * inf, inf);
  // x = W (J W)^+ r, written out with an explicit inverse: the least sum (x_i / w_i)^2 with J x = r.
  vpMatrix W(7, 7, 0.0);
  for (unsigned int i = 0; i < 7; ++i)
    W[i][i] = weights[i];
  const vpMatrix JW = J * W;
  const vpColVector expected = W * JW.t() * (JW * JW.t()).inverseByLU() * r;
  for (unsigned int i = 0; i < 7; ++i)
    EXPECT_NEAR(x[i], expected[i], 1e-12) << "unknown " << i + 1;
  const vpColVector same = damped_least_norm(J, r, weights, 0);
  for (unsigned int i = 0; i < 7; ++i)
    EXPECT_NEAR(x[i], same[i], 1e-12);
}

TEST(BoundedLeastSquares, DampingCapsTheGainOfASingularDirection)
{
  vpMatrix J(2, 2, 0.0);
  J[0][0] = 1;
  J[1][1] = 1e-6;  // nearly singular
  const vpColVector r({0.5, 1e-3});
  const vpColVector undamped = damped_least_norm(J, r, {}, 0);
  EXPECT_NEAR(undamped[1], 1e3, 1e-6);
  const double damping = 0.01;
  const vpColVector damped = damped_least_norm(J, r, {}, damping);
  EXPECT_NEAR(damped[0], 0.5, 1e-12) << "singular values above the damping are inverted exactly";
  EXPECT_NEAR(damped[1], 1e-6 / (damping * damping) * 1e-3, 1e-12);  // s / lambda^2
  EXPECT_LE(std::abs(damped[1]), 1e-3 / damping);
  EXPECT_THROW(damped_least_norm(J, r, vpColVector({1, 0}), 0), std::invalid_argument);
  EXPECT_THROW(bounded_least_squares(J, r, {}, 0, vpColVector({1, 0}), vpColVector({0, 0})), std::invalid_argument);
}

TEST(JointLimitAvoidance, ActsOnlyInsideTheActivationZonesAndPullsOutward)
{
  const Pa10At arm;
  const RobotLimits &limits = arm.limits();
  std::mt19937 rng(5);
  const vpMatrix J = random_matrix(rng, 6, 7);
  JointLimitAvoidanceOptions options;
  vpColVector q = arm.state.configuration.joints;  // every joint well inside its range at q0
  EXPECT_EQ(joint_limit_avoidance(J, q, limits, options).frobeniusNorm(), 0.0) << "no pull to mid-range";
  for (unsigned int i = 0; i < kPa10Joints; ++i) {
    for (const double side : {-1.0, 1.0}) {
      vpColVector in_zone = q;
      const double range = limits.position_max[i] - limits.position_min[i];
      in_zone[i] = side > 0 ? limits.position_max[i] - 0.03 * range : limits.position_min[i] + 0.03 * range;
      const vpColVector pull = joint_limit_avoidance(J, in_zone, limits, options);
      EXPECT_LT(side * pull[i], 0) << "joint " << i + 1 << " must be pulled away from its limit";
      EXPECT_LT((J * pull).frobeniusNorm(), 1e-9 * (1 + pull.frobeniusNorm())) << "in the task's null space";
    }
  }
}

// 10,000 random steps from postures with joints inside their activation zones, toward random
// targets: the joints never cross a limit, and the step stays within the velocity limits.
TEST(JointLimitAvoidance, AJointInItsZoneNeverCrossesItsLimit)
{
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0, 1);
  const RobotLimits limits = Pa10KinematicModel().limits();
  int in_zone = 0, pressed_toward = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    JointVector q = pa10_start_configuration();
    for (unsigned int i = 0; i < kPa10Joints; ++i) {
      const double range = limits.position_max[i] - limits.position_min[i];
      if (unit(rng) < 0.3)  // in a zone, up to the limit itself
        q[i] = unit(rng) < 0.5 ? limits.position_max[i] - 0.1 * range * unit(rng)
                               : limits.position_min[i] + 0.1 * range * unit(rng);
    }
    const Pa10At arm(q);
    const vpHomogeneousMatrix camera = arm.camera_pose();
    std::vector<vpPoint> points;
    for (int n = 0; n < 4; ++n) {
      const vpColVector p = camera * vpColVector({0.2 * (unit(rng) - 0.5), 0.2 * (unit(rng) - 0.5), 0.3 + unit(rng), 1});
      points.emplace_back(p[0], p[1], p[2]);
    }
    const vpColVector screw({0.1 * (unit(rng) - 0.5), 0.1 * (unit(rng) - 0.5), 0.1 * (unit(rng) - 0.5),
                             0.4 * (unit(rng) - 0.5), 0.4 * (unit(rng) - 0.5), 0.4 * (unit(rng) - 0.5)});
    const std::vector<vpFeaturePoint> desired = project_points(points, camera * vpExponentialMap::direct(screw, 1.0));
    ServoController controller(desired, arm.servo_type(), ServoStepOptions{});
    const double duration = 0.02 + 0.2 * unit(rng);
    const ServoStep step = controller.step(arm.model, arm.state, points, duration);
    for (unsigned int i = 0; i < kPa10Joints; ++i) {
      const double range = limits.position_max[i] - limits.position_min[i];
      const bool zone = q[i] > limits.position_max[i] - 0.1 * range || q[i] < limits.position_min[i] + 0.1 * range;
      in_zone += zone;
      const double next = q[i] + step.velocity[i] * duration;
      ASSERT_GE(next, limits.position_min[i] - 1e-12) << "trial " << trial << " joint " << i + 1;
      ASSERT_LE(next, limits.position_max[i] + 1e-12) << "trial " << trial << " joint " << i + 1;
      ASSERT_LE(std::abs(step.velocity[i]), limits.velocity_max[i] * (1 + 1e-9)) << "trial " << trial;
      pressed_toward += zone && (next == limits.position_max[i] || next == limits.position_min[i]);
    }
  }
  EXPECT_GT(in_zone, 10000) << "the trials must put joints in their zones";
  std::cout << "checked 10000 servo steps with " << in_zone << " joints inside an activation zone (" << pressed_toward
            << " stopped exactly at a limit): no joint crossed its limit\n";
}

TEST(TargetPrediction, ExtrapolatesConstantVelocityMotionsExactly)
{
  // A rigid motion repeated each step (a screw), applied to three non-collinear points.
  const vpHomogeneousMatrix motion = vpExponentialMap::direct(vpColVector({0.01, -0.02, 0.005, 0.03, -0.02, 0.04}), 1.0);
  std::vector<vpPoint> now{vpPoint(0.1, 0, 1), vpPoint(-0.05, 0.08, 1.1), vpPoint(0, -0.1, 0.9), vpPoint(0.05, 0.05, 1)};
  const auto moved = [&](const std::vector<vpPoint> &points) {
    std::vector<vpPoint> out;
    for (const vpPoint &p : points) {
      const vpColVector w = motion * vpColVector({p.get_oX(), p.get_oY(), p.get_oZ(), 1});
      out.emplace_back(w[0], w[1], w[2]);
    }
    return out;
  };
  TargetPredictor rigid(Prediction::pose), per_point(Prediction::feed_forward), none(Prediction::none);
  for (TargetPredictor *p : {&rigid, &per_point, &none}) {
    const std::vector<vpPoint> first = p->predict(now);
    EXPECT_EQ(first[0].get_oX(), now[0].get_oX()) << "no history: the points stay";
  }
  const std::vector<vpPoint> next = moved(now), after = moved(next);
  const std::vector<vpPoint> predicted = rigid.predict(next);
  const std::vector<vpPoint> linear = per_point.predict(next);
  const std::vector<vpPoint> held = none.predict(next);
  for (std::size_t i = 0; i < now.size(); ++i) {
    EXPECT_NEAR(predicted[i].get_oX(), after[i].get_oX(), 1e-12);
    EXPECT_NEAR(predicted[i].get_oY(), after[i].get_oY(), 1e-12);
    EXPECT_NEAR(predicted[i].get_oZ(), after[i].get_oZ(), 1e-12);
    // Per point: the displacement repeated, exact up to the chord of the rotation.
    EXPECT_NEAR(linear[i].get_oX(), 2 * next[i].get_oX() - now[i].get_oX(), 1e-15);
    EXPECT_NEAR(linear[i].get_oX(), after[i].get_oX(), 5e-3);
    EXPECT_EQ(held[i].get_oX(), next[i].get_oX());
  }
  rigid.forget();
  EXPECT_EQ(rigid.predict(after)[0].get_oX(), after[0].get_oX()) << "after forget() no history";
}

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
