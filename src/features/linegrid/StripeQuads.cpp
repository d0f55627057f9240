// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/StripeQuads.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace vservo {
namespace {

// Where candidates a and b cross, when the crossing lies on both of them (within half the
// other's width plus the support gap the coarse search allows).
std::optional<cv::Point2d> crossing(const StripeCandidate &a, const StripeCandidate &b, double sin_min_angle,
                                    double tolerance)
{
  const double cross = a.direction.x * b.direction.y - a.direction.y * b.direction.x;
  if (std::abs(cross) < sin_min_angle)
    return std::nullopt;
  const cv::Point2d d = b.origin - a.origin;
  const double ta = (d.x * b.direction.y - d.y * b.direction.x) / cross;
  const cv::Point2d p = a.at(ta);
  const double tb = (p - b.origin).dot(b.direction);
  const double reach_a = 0.5 * b.width + tolerance, reach_b = 0.5 * a.width + tolerance;
  if (ta < a.begin - reach_a || ta > a.end + reach_a || tb < b.begin - reach_b || tb > b.end + reach_b)
    return std::nullopt;
  return p;
}

double signed_area(const std::array<cv::Point2d, 4> &q)
{
  double area = 0.0;
  for (int k = 0; k < 4; ++k)
    area += q[k].x * q[(k + 1) % 4].y - q[(k + 1) % 4].x * q[k].y;
  return 0.5 * area;
}

bool convex(const std::array<cv::Point2d, 4> &q)
{
  int positive = 0, negative = 0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d e1 = q[(k + 1) % 4] - q[k], e2 = q[(k + 2) % 4] - q[(k + 1) % 4];
    (e1.x * e2.y - e1.y * e2.x > 0.0 ? positive : negative)++;
  }
  return positive == 4 || negative == 4;
}

bool inside(const cv::Point2d &p, const cv::Size &size)
{
  return p.x >= 0.0 && p.y >= 0.0 && p.x <= size.width - 1.0 && p.y <= size.height - 1.0;
}

}  // namespace

std::vector<StripeQuad> stripe_quads(const std::vector<StripeCandidate> &candidates, const cv::Size &image_size,
                                     const LineGridParams &params, int wide_sides, double corner_reach)
{
  const int n = static_cast<int>(candidates.size());
  const double sin_min_angle = std::sin(params.min_crossing_angle_deg * CV_PI / 180.0);
  const double tolerance = 2.0 * params.max_line_gap;
  // corners: crossings within corner_reach; crossings: within the support's tolerance (a pair).
  std::vector<std::optional<cv::Point2d>> corners(n * n), crossings(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      corners[i * n + j] = corners[j * n + i] =
          crossing(candidates[i], candidates[j], sin_min_angle, std::max(tolerance, corner_reach));
      crossings[i * n + j] = crossings[j * n + i] =
          corner_reach > tolerance ? crossing(candidates[i], candidates[j], sin_min_angle, tolerance)
                                   : corners[i * n + j];
    }

  std::vector<StripeQuad> quads;
  // i1 is the smallest index of the four, so each quadrilateral comes up once.
  for (int i1 = 0; i1 < n; ++i1)
    for (int i2 = i1 + 1; i2 < n; ++i2) {
      if (crossings[i1 * n + i2])
        continue;
      for (int j1 = i1 + 1; j1 < n; ++j1) {
        if (j1 == i2 || !corners[i1 * n + j1] || !corners[i2 * n + j1])
          continue;
        for (int j2 = j1 + 1; j2 < n; ++j2) {
          if (j2 == i2 || crossings[j1 * n + j2] || !corners[i1 * n + j2] || !corners[i2 * n + j2])
            continue;
          // Sides: i1 (corner 3 -> 0), j1 (0 -> 1), i2 (1 -> 2), j2 (2 -> 3).
          const std::array<int, 4> sides = {j1, i2, j2, i1};
          int wide = 0;
          for (const int side : sides)
            wide += candidates[side].wide ? 1 : 0;
          if (wide != wide_sides)
            continue;
          StripeQuad q;
          q.corners = {*corners[i1 * n + j1], *corners[i2 * n + j1], *corners[i2 * n + j2], *corners[i1 * n + j2]};
          for (int k = 0; k < 4; ++k)
            q.wide_side[k] = candidates[sides[k]].wide;
          if (!convex(q.corners))
            continue;
          bool ok = true;
          for (int k = 0; k < 4 && ok; ++k)
            ok = inside(q.corners[k], image_size) && cv::norm(q.corners[(k + 1) % 4] - q.corners[k]) >= params.min_side;
          if (!ok)
            continue;
          if (signed_area(q.corners) < 0.0) {
            // Reverse the order: corners 0 3 2 1, sides 3 2 1 0.
            std::swap(q.corners[1], q.corners[3]);
            q.wide_side = {q.wide_side[3], q.wide_side[2], q.wide_side[1], q.wide_side[0]};
          }
          quads.push_back(q);
        }
      }
    }
  return quads;
}

}  // namespace vservo
