// The velocity-weighted servo step against its closed form, and what the weighting buys:
// the same image motion at a smaller worst joint-rate ratio.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "robot/Pa10Kinematics.h"
#include "robot/Pa10Model.h"
#include "robot/ServoLaw.h"

namespace vservo {
namespace {

constexpr double kF = 823.0;

// Three points around the image centre at 0.5 m, each wanted somewhere else.
vpMatrix three_point_jacobian(const JointVector &q, vpColVector &du)
{
  const std::vector<PointDisplacement> points{
      {-160, -150, 0.5, 12, -7}, {170, -150, 0.5, -4, 9}, {-160, 160, 0.5, 6, 3}};
  du.resize(6);
  for (std::size_t i = 0; i < points.size(); ++i) {
    du[2 * i] = points[i].du;
    du[2 * i + 1] = points[i].dv;
  }
  return image_to_joint_jacobian(make_pa10_model(), q, points, kF);
}

double worst_rate_ratio(const vpColVector &dq, const JointLimits &limits)
{
  double worst = 0;
  for (int i = 0; i < kPa10Joints; ++i)
    worst = std::max(worst, std::abs(dq[i]) / limits.velocity_max[i]);
  return worst;
}

TEST(WeightedServoStep, IsTheWeightedLeastNormSolution)
{
  const JointLimits limits = make_pa10_model().limits;
  vpColVector du;
  const vpMatrix Z = three_point_jacobian(pa10_start_configuration(), du);
  const vpColVector w = velocity_limit_weights(limits);
  // min sum (dq_i / w_i)^2 subject to Z dq = du: dq = W^2 Z^T (Z W^2 Z^T)^-1 du.
  vpMatrix W2(kPa10Joints, kPa10Joints, 0.0);
  for (int i = 0; i < kPa10Joints; ++i)
    W2[i][i] = w[i] * w[i];
  const vpColVector expected = W2 * Z.t() * (Z * W2 * Z.t()).inverseByLU() * du;
  const vpColVector dq = weighted_damped_least_norm_solve(Z, du, 0.0, w);
  for (int i = 0; i < kPa10Joints; ++i)
    EXPECT_NEAR(dq[i], expected[i], 1e-9) << "joint " << i + 1;
  const vpColVector residual = Z * dq - du;
  EXPECT_LT(residual.frobeniusNorm(), 1e-9);
}

TEST(WeightedServoStep, EqualWeightsGiveTheUnweightedStep)
{
  vpColVector du;
  const vpMatrix Z = three_point_jacobian(pa10_start_configuration(), du);
  const vpColVector ones(kPa10Joints, 1.0);
  const vpColVector a = weighted_damped_least_norm_solve(Z, du, 30.0, ones);
  const vpColVector b = damped_least_norm_solve(Z, du, 30.0);
  for (int i = 0; i < kPa10Joints; ++i)
    EXPECT_NEAR(a[i], b[i], 1e-12) << "joint " << i + 1;
}

TEST(WeightedServoStep, SameImageMotionAtALowerWorstRateRatio)
{
  const JointLimits limits = make_pa10_model().limits;
  const vpColVector w = velocity_limit_weights(limits);
  EXPECT_DOUBLE_EQ(*std::min_element(w.data, w.data + w.size()), 1.0);  // the slowest joint is the unit
  // The start configuration and one the AprilTag loop reached on the project's medium motion
  // with equal weights (the base joint saturated there).
  for (const JointVector &q : {pa10_start_configuration(), JointVector{-0.65, -0.39, 0.93, 1.29, -0.46, 0.61, 0.48}}) {
    vpColVector du;
    const vpMatrix Z = three_point_jacobian(q, du);
    const vpColVector weighted = weighted_damped_least_norm_solve(Z, du, 0.0, w);
    const vpColVector equal = damped_least_norm_solve(Z, du, 0.0);
    EXPECT_LT((Z * weighted - du).frobeniusNorm(), 1e-9);
    EXPECT_LT((Z * equal - du).frobeniusNorm(), 1e-9);
    EXPECT_LT(worst_rate_ratio(weighted, limits), worst_rate_ratio(equal, limits));
  }
}

TEST(WeightedServoStep, RejectsBadWeights)
{
  vpColVector du;
  const vpMatrix Z = three_point_jacobian(pa10_start_configuration(), du);
  EXPECT_THROW(weighted_damped_least_norm_solve(Z, du, 0.0, vpColVector(6, 1.0)), std::invalid_argument);
  vpColVector w(kPa10Joints, 1.0);
  w[2] = 0.0;
  EXPECT_THROW(weighted_damped_least_norm_solve(Z, du, 0.0, w), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
