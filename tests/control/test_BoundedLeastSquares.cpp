// SPDX-License-Identifier: GPL-2.0-or-later
// The bounded least-squares solve of the servo step, against an exhaustive search over active
// sets; the weighted least-norm closed form; the damping of singular directions.

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "support/RandomMatrices.h"
#include <vservo/control/BoundedLeastSquares.h>

namespace vservo {
namespace {

using test::random_matrix;
using test::random_vector;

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

}  // namespace
}  // namespace vservo
