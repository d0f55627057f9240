// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/color/ColorPlateEdges.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <vservo/features/color/ColorMarkerLayout.h>

namespace vservo::color_marker {
namespace {

constexpr double kSide = 250.0;
/// Profiles along an edge: this many, over its middle 90 % (the corners are rounded by blur).
constexpr int kProfiles = 40;
/// Samples of a profile: every half pixel.
constexpr double kProfileStep = 0.5;
/// Crossings further than this (px) from the fitted line are dropped before the refit.
constexpr double kMaxLineResidualPx = 1.5;
/// A measured edge needs this many crossings on its line, over this fraction of its length.
constexpr int kMinCrossings = 8;
constexpr double kMinSpan = 0.2;

double greenness(const cv::Mat &image, const cv::Point2d &p)
{
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  if (x < 0 || y < 0 || x + 1 >= image.cols || y + 1 >= image.rows)
    return NAN;
  const double fx = p.x - x, fy = p.y - y;
  double g = 0.0, sum = 0.0;
  const std::array<std::pair<cv::Point, double>, 4> taps{{{{x, y}, (1 - fx) * (1 - fy)},
                                                          {{x + 1, y}, fx * (1 - fy)},
                                                          {{x, y + 1}, (1 - fx) * fy},
                                                          {{x + 1, y + 1}, fx * fy}}};
  for (const auto &[at, weight] : taps) {
    const cv::Vec3b &c = image.at<cv::Vec3b>(at);
    g += weight * c[1];
    sum += weight * (c[0] + c[1] + c[2] + 1.0);
  }
  return g / sum;
}

struct Line {
  cv::Point2d point, direction;
};

/// Where the greenness profile from `inside` to `outside` crosses halfway, or nullopt.
std::optional<cv::Point2d> crossing(const cv::Mat &image, const cv::Point2d &inside, const cv::Point2d &outside,
                                    const ColorClassifier &classify)
{
  const cv::Point inside_pixel(static_cast<int>(std::lround(inside.x)), static_cast<int>(std::lround(inside.y)));
  if (!cv::Rect(0, 0, image.cols, image.rows).contains(inside_pixel) ||
      classify(image.at<cv::Vec3b>(inside_pixel)) != ColorClass::plate)
    return std::nullopt;
  const double length = cv::norm(outside - inside);
  const int count = static_cast<int>(length / kProfileStep);
  if (count < 4)
    return std::nullopt;
  // The profile ends where the image does: an edge near the border is still measured.
  std::vector<double> profile;
  for (int k = 0; k <= count; ++k) {
    const double g = greenness(image, inside + (outside - inside) * (static_cast<double>(k) / count));
    if (!std::isfinite(g))
      break;
    profile.push_back(g);
  }
  if (profile.size() < static_cast<std::size_t>(count) * 2 / 3)
    return std::nullopt;
  const int last = static_cast<int>(profile.size()) - 1;
  const double plate = profile.front(), beyond = profile.back();
  if (plate - beyond < 0.12)
    return std::nullopt;  // the outside is as green as the plate: no edge to see
  const double half = 0.5 * (plate + beyond);
  // The first crossing from the plate side: the plate is one region, what lies beyond is not.
  for (int k = 1; k <= last; ++k) {
    const double a = profile[static_cast<std::size_t>(k - 1)], b = profile[static_cast<std::size_t>(k)];
    if (a >= half && b < half) {
      const double t = (k - 1 + (a - half) / (a - b)) / count;
      return inside + (outside - inside) * t;
    }
  }
  return std::nullopt;
}

/// Line through the points (least squares), refitted once without the points off it.
std::optional<Line> robust_line(std::vector<cv::Point2f> points, double edge_length)
{
  for (int round = 0; round < 3; ++round) {
    if (static_cast<int>(points.size()) < kMinCrossings)
      return std::nullopt;
    cv::Vec4f fitted;
    cv::fitLine(points, fitted, cv::DIST_HUBER, 0, 0.01, 0.01);
    const Line line{{fitted[2], fitted[3]}, {fitted[0], fitted[1]}};
    const cv::Point2d normal(-line.direction.y, line.direction.x);
    std::vector<cv::Point2f> kept;
    double lo = INFINITY, hi = -INFINITY;
    for (const cv::Point2f &p : points) {
      const cv::Point2d d = cv::Point2d(p) - line.point;
      if (std::abs(d.dot(normal)) <= kMaxLineResidualPx) {
        kept.push_back(p);
        lo = std::min(lo, d.dot(line.direction));
        hi = std::max(hi, d.dot(line.direction));
      }
    }
    if (kept.size() == points.size())
      return hi - lo >= kMinSpan * edge_length ? std::optional<Line>(line) : std::nullopt;
    points = std::move(kept);
  }
  return std::nullopt;
}

std::optional<cv::Point2d> intersection(const Line &a, const Line &b)
{
  const double det = a.direction.x * b.direction.y - a.direction.y * b.direction.x;
  if (std::abs(det) < 0.2)
    return std::nullopt;  // nearly parallel: a view this oblique gives no usable corner
  const cv::Point2d d = b.point - a.point;
  const double t = (d.x * b.direction.y - d.y * b.direction.x) / det;
  return a.point + t * a.direction;
}

}  // namespace

std::array<cv::Point2d, 4> plate_corners_in_artwork()
{
  return {cv::Point2d(-0.5, -0.5), cv::Point2d(kSide - 0.5, -0.5), cv::Point2d(kSide - 0.5, kSide - 0.5),
          cv::Point2d(-0.5, kSide - 0.5)};
}

std::array<std::optional<cv::Point2d>, 4> measure_plate_corners(const cv::Mat &image, const cv::Matx33d &H,
                                                                double search_px, const ColorClassifier &classify)
{
  const std::array<cv::Point2d, 4> corners = plate_corners_in_artwork();
  const cv::Point2d centre = apply(H, {kSide / 2, kSide / 2});
  std::array<std::optional<Line>, 4> edges;
  for (int e = 0; e < 4; ++e) {
    const cv::Point2d a = corners[static_cast<std::size_t>(e)], b = corners[static_cast<std::size_t>((e + 1) % 4)];
    std::vector<cv::Point2f> found;
    const cv::Point2d ia = apply(H, a), ib = apply(H, b);
    const double length = cv::norm(ib - ia);
    for (int k = 0; k < kProfiles; ++k) {
      const double t = 0.05 + 0.9 * (k + 0.5) / kProfiles;
      const cv::Point2d on_edge = apply(H, a + (b - a) * t);
      const cv::Point2d along = apply(H, a + (b - a) * std::min(1.0, t + 0.01)) - apply(H, a + (b - a) * std::max(0.0, t - 0.01));
      cv::Point2d normal(-along.y, along.x);
      normal *= 1.0 / std::max(1e-9, cv::norm(normal));
      if (normal.dot(on_edge - centre) < 0)
        normal = -normal;  // pointing out of the plate
      if (const std::optional<cv::Point2d> c =
              crossing(image, on_edge - normal * search_px, on_edge + normal * search_px, classify))
        found.emplace_back(c->x, c->y);
    }
    edges[static_cast<std::size_t>(e)] = robust_line(found, length);
  }
  std::array<std::optional<cv::Point2d>, 4> measured;
  // Corner k joins edge k-1 (ending at it) and edge k (starting from it).
  for (int k = 0; k < 4; ++k) {
    const std::optional<Line> &before = edges[static_cast<std::size_t>((k + 3) % 4)], &after = edges[static_cast<std::size_t>(k)];
    if (before && after)
      measured[static_cast<std::size_t>(k)] = intersection(*before, *after);
  }
  return measured;
}

}  // namespace vservo::color_marker
