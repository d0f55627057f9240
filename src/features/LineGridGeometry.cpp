#include "features/LineGridGeometry.h"

#include <cmath>
#include <utility>

namespace vservo {

cv::Point2d stripe_point(const Stripe &stripe, double across, double along)
{
  return stripe.vertical ? cv::Point2d(stripe.center + across, along) : cv::Point2d(along, stripe.center + across);
}

StripeSection stripe_section(const cv::Matx33d &H, const Stripe &stripe, double along)
{
  StripeSection s;
  s.center = apply_homography(H, stripe_point(stripe, 0.0, along));
  const cv::Point2d tangent =
      apply_homography(H, stripe_point(stripe, 0.0, along + 1.0)) - apply_homography(H, stripe_point(stripe, 0.0, along - 1.0));
  const double norm = std::hypot(tangent.x, tangent.y);
  s.normal = norm > 0.0 ? cv::Point2d(-tangent.y / norm, tangent.x / norm) : cv::Point2d(1.0, 0.0);
  s.left = (apply_homography(H, stripe_point(stripe, -0.5 * stripe.width, along)) - s.center).dot(s.normal);
  s.right = (apply_homography(H, stripe_point(stripe, 0.5 * stripe.width, along)) - s.center).dot(s.normal);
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

bool near_crossing(const LineGridMarker &marker, const Stripe &stripe, double along, double margin)
{
  for (const Stripe &other : marker.stripes)
    if (other.vertical != stripe.vertical && std::abs(along - other.center) < 0.5 * other.width + margin)
      return true;
  return false;
}

}  // namespace vservo
