// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The step a servo iteration takes: least squares within per-degree-of-freedom bounds, least
// weighted norm among the minimisers, damped near singular Jacobians.
//
// What ViSP 3.5 lacks: vpServo inverts its task Jacobian with a plain Moore-Penrose
// pseudo-inverse, without joint weights, without damping, and without bounds (vpRobot then
// saturates the velocity after the fact, which scales every degree of freedom alike and lags
// the well-seen ones as much as the weakly seen ones).

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>

namespace vservo {

/// x minimising sum_i (x_i / w_i)^2 among the least-squares solutions of J x = r, i.e.
/// x = W (J W)^+ r with W = diag(weights) (empty = all 1). Singular values s of J W below
/// `damping` are inverted as s / damping^2 instead of 1 / s: equal at s = damping, the gain
/// capped at 1 / damping; above it the result is the Moore-Penrose solution.
vpColVector damped_least_norm(const vpMatrix &J, const vpColVector &r, const vpColVector &weights, double damping);

/// x minimising |J x - r|^2 subject to lower <= x <= upper (element-wise; lower <= 0 <= upper
/// is not required, but lower <= upper is), solved by an active-set method: free components take
/// the damped least-norm solution, components that would leave their bounds are fixed there,
/// and a fixed one is released when the gradient says it can improve the fit. Without active
/// bounds it equals damped_least_norm.
vpColVector bounded_least_squares(const vpMatrix &J, const vpColVector &r, const vpColVector &weights,
                                  double damping, const vpColVector &lower, const vpColVector &upper);

}  // namespace vservo
