// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/color/ColorMarkerLayout.h>

#include <algorithm>
#include <cmath>


namespace vservo::color_marker {
namespace {

double cross(const cv::Point2d &a, const cv::Point2d &b) { return a.x * b.y - a.y * b.x; }

cv::Matx33d translation(const cv::Point2d &t) { return cv::Matx33d(1, 0, t.x, 0, 1, t.y, 0, 0, 1); }

/// The exact four-point homography artwork -> image, solved as an 8x8 linear system in
/// coordinates centred on each point set's mean: well conditioned, and a translated marker gives
/// the translated answer to rounding (tracking mode relies on that; an iterative fit such as
/// findHomography's stops after a data-dependent number of steps).
std::optional<cv::Matx33d> homography(const std::array<cv::Point2d, 4> &image_points)
{
  cv::Point2d image_mean(0, 0), artwork_mean(0, 0);
  for (int k = 0; k < 4; ++k) {
    image_mean += 0.25 * image_points[k];
    artwork_mean += 0.25 * kArtworkPoints[k];
  }
  cv::Matx<double, 8, 8> A;
  cv::Vec<double, 8> b;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d a = kArtworkPoints[k] - artwork_mean, i = image_points[k] - image_mean;
    const double rows[2][8] = {{a.x, a.y, 1, 0, 0, 0, -i.x * a.x, -i.x * a.y}, {0, 0, 0, a.x, a.y, 1, -i.y * a.x, -i.y * a.y}};
    for (int c = 0; c < 8; ++c) {
      A(2 * k, c) = rows[0][c];
      A(2 * k + 1, c) = rows[1][c];
    }
    b(2 * k) = i.x;
    b(2 * k + 1) = i.y;
  }
  cv::Vec<double, 8> h;
  if (!cv::solve(A, b, h, cv::DECOMP_LU))
    return std::nullopt;
  const cv::Matx33d centred(h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0);
  cv::Matx33d H = translation(image_mean) * centred * translation(-artwork_mean);
  if (std::abs(H(2, 2)) < 1e-12)
    return std::nullopt;
  return H * (1.0 / H(2, 2));
}

}  // namespace

std::optional<std::array<int, 4>> clockwise_order(const std::array<cv::Point2d, 4> &points, int red)
{
  if (red < 0 || red > 3)
    return std::nullopt;
  cv::Point2d mean(0, 0);
  for (const cv::Point2d &p : points)
    mean += p * 0.25;
  std::array<int, 4> order{0, 1, 2, 3};
  // With y pointing down, a growing atan2 angle turns clockwise on the screen.
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::atan2(points[a].y - mean.y, points[a].x - mean.x) < std::atan2(points[b].y - mean.y, points[b].x - mean.x);
  });
  std::rotate(order.begin(), std::find(order.begin(), order.end(), red), order.end());
  // Strictly convex: every turn is clockwise, by more than a sliver (collinear discs are not a plate).
  double scale = 0.0;
  for (int k = 0; k < 4; ++k)
    scale = std::max(scale, cv::norm(points[order[(k + 1) % 4]] - points[order[k]]));
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d a = points[order[(k + 1) % 4]] - points[order[k]];
    const cv::Point2d b = points[order[(k + 2) % 4]] - points[order[(k + 1) % 4]];
    if (cross(a, b) <= 0.05 * scale * scale)
      return std::nullopt;
  }
  return order;
}

cv::Point2d apply(const cv::Matx33d &H, const cv::Point2d &p)
{
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

ImageEllipse project_circle(const cv::Matx33d &H, const cv::Point2d &c, double r)
{
  // The circle as a conic x^T C x = 0; its image is H^-T C H^-1.
  const cv::Matx33d circle(1, 0, -c.x, 0, 1, -c.y, -c.x, -c.y, c.x * c.x + c.y * c.y - r * r);
  const cv::Matx33d Hinv = H.inv();
  const cv::Matx33d image = Hinv.t() * circle * Hinv;
  const cv::Matx22d quadratic(image(0, 0), image(0, 1), image(1, 0), image(1, 1));
  const cv::Vec2d centre = -(quadratic.inv() * cv::Vec2d(image(0, 2), image(1, 2)));
  const double det2 = cv::determinant(quadratic);
  const double area = CV_PI * std::abs(cv::determinant(image)) / std::pow(std::abs(det2), 1.5);
  return {cv::Point2d(centre[0], centre[1]), area};
}

std::optional<MarkerFit> fit_marker(const std::array<cv::Point2d, 4> &centroids, bool correct_perspective)
{
  std::array<cv::Point2d, 4> centres = centroids;
  std::optional<cv::Matx33d> H = homography(centres);
  const int rounds = correct_perspective ? 2 : 0;
  for (int round = 0; round < rounds && H; ++round) {
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d bias = project_circle(*H, kArtworkPoints[k], kDiscRadius).centre - apply(*H, kArtworkPoints[k]);
      centres[k] = centroids[k] - bias;
    }
    H = homography(centres);
  }
  if (!H)
    return std::nullopt;
  return marker_fit(*H);
}

MarkerFit marker_fit(const cv::Matx33d &H)
{
  MarkerFit fit;
  fit.artwork_to_image = H;
  for (int k = 0; k < 4; ++k)
    fit.points[k] = apply(H, kArtworkPoints[k]);
  fit.centre = apply(H, kArtworkCentre);
  return fit;
}

}  // namespace vservo::color_marker
