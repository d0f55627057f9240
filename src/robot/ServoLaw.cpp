#include "robot/ServoLaw.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "robot/ImageJacobian.h"
#include "robot/Pa10Kinematics.h"

namespace vservo {

vpMatrix image_to_joint_jacobian(const Pa10Model &model, const JointVector &q,
                                 const std::vector<PointDisplacement> &points, double focal_px)
{
  if (points.empty())
    throw std::invalid_argument("servo law needs at least one tracked point");
  vpMatrix image_jacobian;
  for (const PointDisplacement &p : points)
    image_jacobian.stack(point_image_jacobian(p.u, p.v, p.z, focal_px));
  return image_jacobian * camera_jacobian_camera(model, q);
}

vpColVector damped_least_norm_solve(const vpMatrix &Z, const vpColVector &du, double damping)
{
  // SVD of Z^T (n x m, n >= m here) so that Z = V S U^T; vpMatrix::svd overwrites its argument with U.
  vpMatrix U = Z.t();
  vpColVector s;
  vpMatrix V;
  U.svd(s, V);
  const double s_max = s.size() ? s.getMaxValue() : 0.0;
  vpColVector dq(Z.getCols(), 0.0);
  for (unsigned int k = 0; k < s.size(); ++k) {
    const double sk = s[k];
    if (sk <= 1e-12 * s_max)
      continue;  // exactly rank-deficient directions carry no information
    const double inverse = sk >= damping ? 1 / sk : sk / (damping * damping);
    // component of du along the k-th left singular vector (column k of V), mapped back
    double along = 0;
    for (unsigned int r = 0; r < du.size(); ++r)
      along += V[r][k] * du[r];
    for (unsigned int c = 0; c < dq.size(); ++c)
      dq[c] += U[c][k] * inverse * along;
  }
  return dq;
}

vpColVector weighted_damped_least_norm_solve(const vpMatrix &Z, const vpColVector &du, double damping,
                                             const vpColVector &weight)
{
  if (weight.size() != Z.getCols())
    throw std::invalid_argument("weighted solve: " + std::to_string(weight.size()) + " weights for " +
                                std::to_string(Z.getCols()) + " joints");
  vpMatrix ZW = Z;
  for (unsigned int c = 0; c < Z.getCols(); ++c) {
    if (!(weight[c] > 0))
      throw std::invalid_argument("weighted solve: joint weights must be > 0");
    for (unsigned int r = 0; r < Z.getRows(); ++r)
      ZW[r][c] *= weight[c];
  }
  vpColVector dq = damped_least_norm_solve(ZW, du, damping);
  for (unsigned int c = 0; c < dq.size(); ++c)
    dq[c] *= weight[c];
  return dq;
}

vpColVector velocity_limit_weights(const JointLimits &limits, double exponent)
{
  const double slowest = *std::min_element(limits.velocity_max.begin(), limits.velocity_max.end());
  vpColVector weight(kPa10Joints);
  for (int i = 0; i < kPa10Joints; ++i)
    weight[i] = std::pow(limits.velocity_max[i] / slowest, exponent);
  return weight;
}

JointVector image_jacobian_step(const Pa10Model &model, const JointVector &q,
                                const std::vector<PointDisplacement> &points, double focal_px, double damping)
{
  const vpMatrix Z = image_to_joint_jacobian(model, q, points, focal_px);
  vpColVector du(static_cast<unsigned int>(2 * points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    du[2 * i] = points[i].du;
    du[2 * i + 1] = points[i].dv;
  }
  const vpColVector dq = damped_least_norm_solve(Z, du, damping);
  JointVector step{};
  for (int i = 0; i < kPa10Joints; ++i)
    step[i] = dq[i];
  return step;
}

}  // namespace vservo
