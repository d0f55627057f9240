// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/color/DiscBlob.h>

#include <algorithm>
#include <cmath>

namespace vservo {
namespace {

struct Axes {
  double major_variance, minor_variance, angle;
};

Axes principal_axes(const cv::Matx22d &c)
{
  const double mean = 0.5 * (c(0, 0) + c(1, 1));
  const double half_diff = 0.5 * (c(0, 0) - c(1, 1));
  const double root = std::sqrt(half_diff * half_diff + c(0, 1) * c(0, 1));
  return {mean + root, std::max(mean - root, 0.0), 0.5 * std::atan2(2.0 * c(0, 1), c(0, 0) - c(1, 1))};
}

}  // namespace

std::vector<cv::Point2d> ellipse_ring(const DiscBlob &blob, double scale, int count)
{
  const Axes axes = principal_axes(blob.covariance);
  const double a = 2.0 * scale * std::sqrt(axes.major_variance);
  const double b = 2.0 * scale * std::sqrt(axes.minor_variance);
  const double ca = std::cos(axes.angle), sa = std::sin(axes.angle);
  std::vector<cv::Point2d> ring;
  ring.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double t = 2.0 * CV_PI * k / count;
    const double x = a * std::cos(t), y = b * std::sin(t);
    ring.emplace_back(blob.centre.x + ca * x - sa * y, blob.centre.y + sa * x + ca * y);
  }
  return ring;
}

double axis_ratio(const cv::Matx22d &covariance)
{
  const Axes axes = principal_axes(covariance);
  return axes.major_variance > 0.0 ? std::sqrt(axes.minor_variance / axes.major_variance) : 0.0;
}

double minor_radius(const cv::Matx22d &covariance) { return 2.0 * std::sqrt(principal_axes(covariance).minor_variance); }

}  // namespace vservo
