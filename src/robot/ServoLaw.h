#pragma once
// The image-Jacobian servo law: joint displacement from desired image displacements.

#include <vector>

#include <visp3/core/vpMatrix.h>

#include "robot/Pa10Model.h"

namespace vservo {

/// One tracked point: where it is now (pixels relative to the principal point), its depth,
/// and the displacement wanted for it (target - current, pixels).
struct PointDisplacement {
  double u = 0;
  double v = 0;
  double z = 0.5;
  double du = 0;
  double dv = 0;
};

/// Z(q) = J_image * S(q) * J(q): 2n x 7, maps joint displacements to pixel displacements.
vpMatrix image_to_joint_jacobian(const Pa10Model &model, const JointVector &q,
                                 const std::vector<PointDisplacement> &points, double focal_px);

/// Least-norm solution dq = Z^T (Z Z^T)^-1 du (the Moore-Penrose pseudo-inverse, computed
/// by SVD). Near a singularity 1/s of the smallest singular values would blow dq up, so
/// singular values below lambda = `damping` are damped: 1/s becomes s / lambda^2, which
/// meets 1/s at s = lambda and caps the gain at 1/lambda. Singular values above lambda are
/// inverted exactly, so away from singularities this is the Moore-Penrose solution.
/// With 1 or 2 points the 7 joints leave a null space; the least-norm answer moves none of it.
JointVector image_jacobian_step(const Pa10Model &model, const JointVector &q,
                                const std::vector<PointDisplacement> &points, double focal_px, double damping = 0);

/// Damped least-norm solve of Z dq = du for any m x n matrix Z (see image_jacobian_step).
vpColVector damped_least_norm_solve(const vpMatrix &Z, const vpColVector &du, double damping);

/// The same solve with joint i's step measured in units of weight_i: it minimises
/// sum_i (dq_i / weight_i)^2 instead of sum_i dq_i^2, i.e. it solves (Z W) x = du, dq = W x with
/// W = diag(weight). With weight_i proportional to joint i's velocity limit, a wanted motion
/// is spread over the joints by how fast each can move, so no slow joint saturates while fast
/// ones idle. `damping` applies to the singular values of Z W.
vpColVector weighted_damped_least_norm_solve(const vpMatrix &Z, const vpColVector &du, double damping,
                                             const vpColVector &weight);

/// (velocity_max_i / min_j velocity_max_j)^exponent: weights for weighted_damped_least_norm_solve
/// with the slowest joint as the unit (so a damping in px/rad keeps its meaning for that joint).
/// exponent 1 shares a motion in proportion to the limits, 0.5 halfway (in log terms) between
/// that and equal weights.
vpColVector velocity_limit_weights(const JointLimits &limits, double exponent = 1.0);

}  // namespace vservo
