// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/BoundedLeastSquares.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace vservo {
namespace {

void check_weights(const vpColVector &weights, unsigned int columns)
{
  if (weights.size() != columns)
    throw std::invalid_argument("least-norm solve: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(columns) + " unknowns");
  for (unsigned int c = 0; c < columns; ++c)
    if (!(weights[c] > 0) || !std::isfinite(weights[c]))
      throw std::invalid_argument("least-norm solve: weights must be finite and > 0");
}

// Columns `keep` of J, each scaled by its weight.
vpMatrix weighted_columns(const vpMatrix &J, const vpColVector &weights, const std::vector<unsigned int> &keep)
{
  vpMatrix out(J.getRows(), static_cast<unsigned int>(keep.size()));
  for (unsigned int c = 0; c < keep.size(); ++c)
    for (unsigned int r = 0; r < J.getRows(); ++r)
      out[r][c] = J[r][keep[c]] * weights[keep[c]];
  return out;
}

// Damped least-norm solution of A y = r for any m x n matrix A.
vpColVector damped_solve(const vpMatrix &A, const vpColVector &r, double damping)
{
  vpColVector y(A.getCols(), 0.0);
  if (A.getCols() == 0 || A.getRows() == 0)
    return y;
  // vpMatrix::svd wants at least as many rows as columns and overwrites its argument with U:
  // M = U S V^T. For a wide A, M = A^T, so A's left singular vectors are V's columns.
  const bool wide = A.getCols() >= A.getRows();
  vpMatrix U = wide ? A.t() : A;
  vpColVector s;
  vpMatrix V;
  U.svd(s, V);
  const vpMatrix &left = wide ? V : U;
  const vpMatrix &right = wide ? U : V;
  const double s_max = s.getMaxValue();
  for (unsigned int k = 0; k < s.size(); ++k) {
    const double sk = s[k];
    if (!(sk > 1e-12 * s_max))
      continue;  // exactly rank-deficient directions carry no information
    const double inverse = sk >= damping ? 1 / sk : sk / (damping * damping);
    double along = 0;
    for (unsigned int i = 0; i < r.size(); ++i)
      along += left[i][k] * r[i];
    for (unsigned int c = 0; c < y.size(); ++c)
      y[c] += right[c][k] * inverse * along;
  }
  return y;
}

vpColVector solve_on(const vpMatrix &J, const vpColVector &r, const vpColVector &weights, double damping,
                     const std::vector<unsigned int> &free)
{
  const vpColVector y = damped_solve(weighted_columns(J, weights, free), r, damping);
  vpColVector x(J.getCols(), 0.0);
  for (unsigned int c = 0; c < free.size(); ++c)
    x[free[c]] = weights[free[c]] * y[c];
  return x;
}

}  // namespace

vpColVector damped_least_norm(const vpMatrix &J, const vpColVector &r, const vpColVector &weights, double damping)
{
  if (r.size() != J.getRows())
    throw std::invalid_argument("least-norm solve: " + std::to_string(r.size()) + " values for " +
                                std::to_string(J.getRows()) + " rows");
  const vpColVector w = weights.size() ? weights : vpColVector(J.getCols(), 1.0);
  check_weights(w, J.getCols());
  std::vector<unsigned int> all(J.getCols());
  for (unsigned int c = 0; c < all.size(); ++c)
    all[c] = c;
  return solve_on(J, r, w, damping, all);
}

vpColVector bounded_least_squares(const vpMatrix &J, const vpColVector &r, const vpColVector &weights,
                                  double damping, const vpColVector &lower, const vpColVector &upper)
{
  const unsigned int n = J.getCols();
  if (r.size() != J.getRows() || lower.size() != n || upper.size() != n)
    throw std::invalid_argument("bounded least squares: sizes of J (" + std::to_string(J.getRows()) + "x" +
                                std::to_string(n) + "), r and bounds disagree");
  const vpColVector w = weights.size() ? weights : vpColVector(n, 1.0);
  check_weights(w, n);
  for (unsigned int i = 0; i < n; ++i)
    if (!(lower[i] <= upper[i]))
      throw std::invalid_argument("bounded least squares: lower bound above upper bound for unknown " +
                                  std::to_string(i + 1));

  enum class State { free, at_lower, at_upper };
  std::vector<State> state(n, State::free);
  vpColVector x(n);
  for (unsigned int i = 0; i < n; ++i)
    x[i] = std::clamp(0.0, lower[i], upper[i]);
  // Each pass fixes or releases one unknown; 4n passes are far more than n <= 7 ever needs,
  // and stop a cycle that rounding could cause.
  for (unsigned int pass = 0; pass < 4 * n; ++pass) {
    std::vector<unsigned int> free;
    vpColVector rhs = r;
    for (unsigned int i = 0; i < n; ++i) {
      if (state[i] == State::free)
        free.push_back(i);
      else
        for (unsigned int row = 0; row < J.getRows(); ++row)
          rhs[row] -= J[row][i] * x[i];
    }
    const vpColVector z = solve_on(J, rhs, w, damping, free);
    // The longest move from x toward z that stays within the bounds.
    double alpha = 1;
    unsigned int blocking = n;
    for (const unsigned int i : free) {
      if (z[i] > upper[i] && z[i] - x[i] > 0) {
        const double a = (upper[i] - x[i]) / (z[i] - x[i]);
        if (a < alpha)
          alpha = a, blocking = i;
      } else if (z[i] < lower[i] && z[i] - x[i] < 0) {
        const double a = (lower[i] - x[i]) / (z[i] - x[i]);
        if (a < alpha)
          alpha = a, blocking = i;
      }
    }
    for (const unsigned int i : free)
      x[i] += alpha * (z[i] - x[i]);
    if (blocking < n) {
      const bool up = z[blocking] > upper[blocking];
      x[blocking] = up ? upper[blocking] : lower[blocking];
      state[blocking] = up ? State::at_upper : State::at_lower;
      continue;
    }
    // All free unknowns inside: release the fixed one whose gradient most wants it back inside.
    const vpColVector gradient = J.t() * (J * x - r);
    unsigned int release = n;
    double strongest = 1e-12 * (1 + gradient.frobeniusNorm());
    for (unsigned int i = 0; i < n; ++i) {
      const double inward = state[i] == State::at_upper ? gradient[i] : state[i] == State::at_lower ? -gradient[i] : 0;
      if (inward > strongest)
        strongest = inward, release = i;
    }
    if (release == n)
      break;
    state[release] = State::free;
  }
  return x;
}

}  // namespace vservo
