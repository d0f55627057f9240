// SPDX-License-Identifier: GPL-2.0-or-later
#include "ClassicalLineBaseline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace vservo::bench {
namespace {

struct Segment {
  cv::Point2d a, b;
  cv::Point2d direction() const { return (b - a) / cv::norm(b - a); }
};

std::optional<cv::Point2d> intersection(const Segment &s, const Segment &t)
{
  const cv::Point2d d1 = s.b - s.a, d2 = t.b - t.a;
  const double cross = d1.x * d2.y - d1.y * d2.x;
  if (std::abs(cross) < std::sin(30.0 * CV_PI / 180.0) * cv::norm(d1) * cv::norm(d2))
    return std::nullopt;
  const cv::Point2d w = t.a - s.a;
  const double u = (w.x * d2.y - w.y * d2.x) / cross, v = (w.x * d1.y - w.y * d1.x) / cross;
  // On both segments, allowing a quarter of their length beyond the ends (gaps at crossings).
  if (u < -0.25 || u > 1.25 || v < -0.25 || v > 1.25)
    return std::nullopt;
  return s.a + u * d1;
}

bool plausible_square(const std::array<cv::Point2d, 4> &q)
{
  std::array<double, 4> side;
  double turn_sign = 0.0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d e1 = q[(k + 1) % 4] - q[k], e2 = q[(k + 2) % 4] - q[(k + 1) % 4];
    side[k] = cv::norm(e1);
    const double turn = e1.x * e2.y - e1.y * e2.x;
    if (turn_sign * turn < 0.0 || side[k] < 60.0 || side[k] > 700.0)
      return false;
    turn_sign = turn;
  }
  const auto ratio = [](double x, double y) { return std::max(x, y) / std::min(x, y); };
  return ratio(side[0], side[2]) < 1.6 && ratio(side[1], side[3]) < 1.6;
}

}  // namespace

MarkerDetection classical_line_detect(const cv::Mat &bgr)
{
  cv::Mat grey, edges;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Canny(grey, edges, 50, 150);
  std::vector<cv::Vec4i> found;
  cv::HoughLinesP(edges, found, 1.0, CV_PI / 180.0, 80, 60.0, 5.0);
  std::vector<Segment> segments;
  for (const cv::Vec4i &l : found)
    segments.push_back({cv::Point2d(l[0], l[1]), cv::Point2d(l[2], l[3])});

  const int n = static_cast<int>(segments.size());
  std::vector<std::optional<cv::Point2d>> crossing(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      crossing[i * n + j] = crossing[j * n + i] = intersection(segments[i], segments[j]);

  for (int i1 = 0; i1 < n; ++i1)
    for (int i2 = i1 + 1; i2 < n; ++i2) {
      if (std::abs(segments[i1].direction().dot(segments[i2].direction())) < std::cos(20.0 * CV_PI / 180.0))
        continue;
      for (int j1 = 0; j1 < n; ++j1) {
        if (!crossing[i1 * n + j1] || !crossing[i2 * n + j1])
          continue;
        for (int j2 = j1 + 1; j2 < n; ++j2) {
          const auto &a = crossing[i1 * n + j1], &b = crossing[i1 * n + j2], &c = crossing[i2 * n + j2],
                     &d = crossing[i2 * n + j1];
          if (!a || !b || !c || !d)
            continue;
          std::array<cv::Point2d, 4> q = {*a, *b, *c, *d};
          if (!plausible_square(q))
            continue;
          const double area = (q[1] - q[0]).cross(q[2] - q[0]) + (q[2] - q[0]).cross(q[3] - q[0]);
          if (area < 0.0)
            std::swap(q[1], q[3]);
          const int first = static_cast<int>(
              std::min_element(q.begin(), q.end(), [](const cv::Point2d &p, const cv::Point2d &r) { return p.x + p.y < r.x + r.y; }) -
              q.begin());
          MarkerDetection detection;
          detection.found = true;
          cv::Point2d centre(0.0, 0.0);
          for (int k = 0; k < 4; ++k) {
            const cv::Point2d &p = q[(first + k) % 4];
            detection.points.emplace_back(p.y, p.x);
            centre += 0.25 * p;
          }
          detection.center = vpImagePoint(centre.y, centre.x);
          return detection;
        }
      }
    }
  return MarkerDetection::not_found();
}

}  // namespace vservo::bench
