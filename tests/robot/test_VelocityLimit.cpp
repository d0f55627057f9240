// SPDX-License-Identifier: GPL-2.0-or-later
// Velocity and position limits: property tests over random states and steps.

#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include <vservo/robot/VelocityLimit.h>

namespace vservo {
namespace {

struct RandomCase {
  JointVector q;
  JointVector dq;
  double dt;
};

RandomCase random_case(std::mt19937 &rng, const RobotLimits &limits)
{
  RandomCase c{};
  std::uniform_real_distribution<double> unit(0, 1);
  c.dt = std::pow(10.0, -3 + 3 * unit(rng));  // 1 ms .. 1 s
  const double magnitude = std::pow(10.0, -4 + 5 * unit(rng));
  for (int i = 0; i < kPa10Joints; ++i) {
    c.q[i] = limits.position_min[i] + (limits.position_max[i] - limits.position_min[i]) * unit(rng);
    c.dq[i] = magnitude * (2 * unit(rng) - 1);
  }
  return c;
}

class VelocityLimitProperty : public ::testing::TestWithParam<LimitMode> {};

TEST_P(VelocityLimitProperty, NeverExceedsVelocityOrPositionLimits)
{
  const RobotLimits limits = make_pa10_model().limits;
  std::mt19937 rng(GetParam() == LimitMode::scale ? 1 : 2);
  int saturated = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const RandomCase c = random_case(rng, limits);
    const LimitedStep step = limit_joint_step(c.q, c.dq, c.dt, limits, GetParam());
    saturated += step.saturated ? 1 : 0;
    for (int i = 0; i < kPa10Joints; ++i) {
      ASSERT_LE(std::abs(step.dq[i]), c.dt * limits.velocity_max[i] * (1 + 1e-12)) << "trial " << trial;
      ASSERT_GE(c.q[i] + step.dq[i], limits.position_min[i] - 1e-12) << "trial " << trial;
      ASSERT_LE(c.q[i] + step.dq[i], limits.position_max[i] + 1e-12) << "trial " << trial;
      ASSERT_LE(std::abs(step.dq[i]), std::abs(c.dq[i]) + 1e-15) << "limiting never enlarges a joint's step";
    }
    ASSERT_NEAR(step.velocity_ratio_max, velocity_ratio_max(c.dq, c.dt, limits), 1e-15);
  }
  std::cout << "checked 10000 random states and steps (" << (GetParam() == LimitMode::scale ? "scale" : "clamp")
            << " mode), " << saturated << " of them limited: no velocity or position limit exceeded\n";
  // The property must have been exercised on both sides of the limit.
  EXPECT_GT(saturated, 1000);
  EXPECT_LT(saturated, 9000);
}

INSTANTIATE_TEST_SUITE_P(BothModes, VelocityLimitProperty, ::testing::Values(LimitMode::scale, LimitMode::clamp));

TEST(VelocityLimit, ScaleKeepsTheDirectionAndPutsTheWorstJointAtItsLimit)
{
  const RobotLimits limits = make_pa10_model().limits;
  const JointVector q{};
  JointVector dq{};
  dq[0] = 0.5;   // 90 deg/s limit = 1.5708 rad/s
  dq[3] = -0.1;
  const double dt = 0.1;
  const LimitedStep step = limit_joint_step(q, dq, dt, limits, LimitMode::scale);
  EXPECT_TRUE(step.saturated);
  EXPECT_NEAR(std::abs(step.dq[0]), dt * limits.velocity_max[0], 1e-12);
  EXPECT_NEAR(step.dq[3] / step.dq[0], dq[3] / dq[0], 1e-12);
  EXPECT_NEAR(velocity_limit_scale(dq, dt, limits), step.dq[0] / dq[0], 1e-12);
}

TEST(VelocityLimit, ClampLimitsJointsIndependently)
{
  const RobotLimits limits = make_pa10_model().limits;
  JointVector dq{};
  dq[0] = 0.5;
  dq[3] = -0.1;
  const LimitedStep step = limit_joint_step(JointVector{}, dq, 0.1, limits, LimitMode::clamp);
  EXPECT_NEAR(step.dq[0], 0.1 * limits.velocity_max[0], 1e-12);
  EXPECT_DOUBLE_EQ(step.dq[3], -0.1);
}

TEST(VelocityLimit, StopsAtThePositionLimit)
{
  const RobotLimits limits = make_pa10_model().limits;
  JointVector q{};
  q[1] = limits.position_max[1] - 0.01;
  JointVector dq{};
  dq[1] = 0.05;
  const LimitedStep step = limit_joint_step(q, dq, 1.0, limits, LimitMode::scale);
  EXPECT_TRUE(step.saturated);
  EXPECT_NEAR(q[1] + step.dq[1], limits.position_max[1], 1e-15);
}

TEST(VelocityLimit, RejectsNonFiniteInputAndBadTimeStep)
{
  const RobotLimits limits = make_pa10_model().limits;
  JointVector dq{};
  dq[2] = std::nan("");
  EXPECT_THROW(limit_joint_step(JointVector{}, dq, 0.1, limits, LimitMode::scale), std::invalid_argument);
  EXPECT_THROW(limit_joint_step(JointVector{}, JointVector{}, 0.0, limits, LimitMode::scale), std::invalid_argument);
  EXPECT_THROW(limit_joint_step(JointVector{}, JointVector{}, -1.0, limits, LimitMode::clamp), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
