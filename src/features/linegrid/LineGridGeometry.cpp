// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/LineGridGeometry.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace vservo {

cv::Point2d stripe_point(const Stripe &stripe, double across, double along)
{
  return stripe.vertical ? cv::Point2d(stripe.center + across, along) : cv::Point2d(along, stripe.center + across);
}

StripeSection stripe_section(const cv::Matx33d &H, const Stripe &stripe, double along)
{
  const auto image_of = [&](double across, double at) { return apply_homography(H, stripe_point(stripe, across, at)); };
  StripeSection s;
  s.center = image_of(0.0, along);
  const cv::Point2d tangent = image_of(0.0, along + 1.0) - image_of(0.0, along - 1.0);
  const double norm = std::hypot(tangent.x, tangent.y);
  s.normal = norm > 0.0 ? cv::Point2d(-tangent.y / norm, tangent.x / norm) : cv::Point2d(1.0, 0.0);
  // Where the cut centre + u * normal meets each edge's image line: under perspective the
  // edges are not parallel to the centreline, so this differs from the edge point at `along`.
  const auto edge_offset = [&](double across) {
    const cv::Point2d e = image_of(across, along), d = image_of(across, along + 1.0) - image_of(across, along - 1.0);
    const double denominator = s.normal.x * d.y - s.normal.y * d.x;
    const cv::Point2d r = e - s.center;
    return std::abs(denominator) > 1e-12 ? (r.x * d.y - r.y * d.x) / denominator : r.dot(s.normal);
  };
  s.left = edge_offset(-0.5 * stripe.width);
  s.right = edge_offset(0.5 * stripe.width);
  if (s.left > s.right)
    std::swap(s.left, s.right);
  return s;
}

double local_scale(const cv::Matx33d &H, const cv::Point2d &p)
{
  const cv::Point2d o = apply_homography(H, p);
  const cv::Point2d dx = apply_homography(H, p + cv::Point2d(1.0, 0.0)) - o;
  const cv::Point2d dy = apply_homography(H, p + cv::Point2d(0.0, 1.0)) - o;
  return std::sqrt(std::abs(dx.x * dy.y - dx.y * dy.x));
}

void reference_span(const LineGridMarker &marker, const Stripe &stripe, double &begin, double &end)
{
  // Vertical stripes run between the top and bottom reference lines, horizontal ones between left and right.
  const int first = stripe.vertical ? marker.reference_stripes[1] : marker.reference_stripes[0];
  const int second = stripe.vertical ? marker.reference_stripes[3] : marker.reference_stripes[2];
  begin = marker.stripes[first].center;
  end = marker.stripes[second].center;
}

double half_gap(const LineGridMarker &marker, const Stripe &stripe)
{
  double gap = INFINITY;
  for (const Stripe &other : marker.stripes)
    if (&other != &stripe && other.vertical == stripe.vertical)
      gap = std::min(gap, std::abs(other.center - stripe.center) - 0.5 * other.width);
  return 0.5 * gap;
}

bool near_crossing(const LineGridMarker &marker, const Stripe &stripe, double along, double margin)
{
  for (const Stripe &other : marker.stripes)
    if (other.vertical != stripe.vertical && std::abs(along - other.center) < 0.5 * other.width + margin)
      return true;
  return false;
}

}  // namespace vservo
