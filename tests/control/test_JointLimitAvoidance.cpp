// SPDX-License-Identifier: GPL-2.0-or-later
// Joint-limit avoidance: a pull only inside the activation zones, outward and in the task's null
// space; and a property test of servo steps in which no joint crosses its limit.

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>

#include "support/Pa10At.h"
#include "support/RandomMatrices.h"
#include <vservo/control/JointLimitAvoidance.h>
#include <vservo/control/Pa10KinematicModel.h>
#include <vservo/control/ServoController.h>
#include <vservo/robot/Pa10Kinematics.h>

namespace vservo {
namespace {

using test::random_matrix;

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

}  // namespace
}  // namespace vservo
