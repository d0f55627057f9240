// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/RigidMotion.h>

#include <opencv2/calib3d.hpp>

namespace vservo {
namespace {

cv::Point3d world(const vpPoint &p) { return {p.get_oX(), p.get_oY(), p.get_oZ()}; }

}  // namespace

std::optional<vpHomogeneousMatrix> rigid_motion(const std::vector<vpPoint> &from, const std::vector<vpPoint> &to)
{
  if (from.size() < 3 || from.size() != to.size())
    return std::nullopt;
  std::vector<cv::Point3d> a, b;
  for (std::size_t i = 0; i < from.size(); ++i) {
    a.push_back(world(from[i]));
    b.push_back(world(to[i]));
  }
  const cv::Mat motion = cv::estimateAffine3D(a, b, nullptr, true);
  if (motion.empty())
    return std::nullopt;
  const cv::Matx34d m(motion);
  vpHomogeneousMatrix out;
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int c = 0; c < 4; ++c)
      out[r][c] = m(static_cast<int>(r), static_cast<int>(c));
  return out;
}

std::vector<vpPoint> moved_by(const vpHomogeneousMatrix &motion, const std::vector<vpPoint> &points)
{
  std::vector<vpPoint> out;
  for (const vpPoint &p : points) {
    const vpColVector w = motion * vpColVector({p.get_oX(), p.get_oY(), p.get_oZ(), 1.0});
    out.emplace_back(w[0], w[1], w[2]);
  }
  return out;
}

}  // namespace vservo
