// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Random matrices and vectors of normal entries, from the caller's generator, for property tests
// of the linear algebra of the servo step.

#include <random>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>

namespace vservo::test {

inline vpMatrix random_matrix(std::mt19937 &rng, unsigned int rows, unsigned int cols)
{
  std::normal_distribution<double> normal(0, 1);
  vpMatrix A(rows, cols);
  for (unsigned int r = 0; r < rows; ++r)
    for (unsigned int c = 0; c < cols; ++c)
      A[r][c] = normal(rng);
  return A;
}

inline vpColVector random_vector(std::mt19937 &rng, unsigned int n, double scale = 1)
{
  std::normal_distribution<double> normal(0, scale);
  vpColVector v(n);
  for (unsigned int i = 0; i < n; ++i)
    v[i] = normal(rng);
  return v;
}

}  // namespace vservo::test
