// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/color/DiscCentre.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <vservo/core/Statistics.h>

namespace vservo {
namespace {

// Green, because the plate is green and the discs are dark in it (best contrast), and because
// the ground truth was measured on green: the colour channels are offset by up to 0.5 px near
// the image border (lateral chromatic aberration).
constexpr int kChannel = 1;

struct Samples {
  std::vector<cv::Point2d> at;
  std::vector<double> level;
};

Samples sample_green(const cv::Mat &image, const std::vector<cv::Point2d> &points)
{
  Samples s;
  for (const cv::Point2d &p : points) {
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x < 0 || y < 0 || x >= image.cols || y >= image.rows)
      continue;
    s.at.push_back(p);
    s.level.push_back(image.at<cv::Vec3b>(y, x)[kChannel]);
  }
  return s;
}

/// level ~ a + b (x - cx) + c (y - cy): the plate's light varies across a disc in the hard
/// sequence, and a constant plate level would pull the centroid toward the darker side.
struct PlatePlane {
  cv::Vec3d coefficients;
  double at(double dx, double dy) const { return coefficients[0] + coefficients[1] * dx + coefficients[2] * dy; }
};

std::optional<PlatePlane> fit_plate_plane(const Samples &ring, const cv::Point2d &centre)
{
  std::vector<bool> used(ring.level.size(), true);
  PlatePlane plane{};
  // Two passes: the second drops samples that fell on something other than plate (a cable,
  // the plate's edge under strong perspective).
  for (int pass = 0; pass < 2; ++pass) {
    cv::Matx33d normal = cv::Matx33d::zeros();
    cv::Vec3d rhs(0, 0, 0);
    int count = 0;
    for (std::size_t k = 0; k < ring.level.size(); ++k) {
      if (!used[k])
        continue;
      const cv::Vec3d row(1.0, ring.at[k].x - centre.x, ring.at[k].y - centre.y);
      normal += row * row.t();
      rhs += row * ring.level[k];
      ++count;
    }
    if (count < 12)
      return std::nullopt;
    plane.coefficients = normal.solve(rhs, cv::DECOMP_CHOLESKY);
    if (!std::isfinite(plane.coefficients[0]) || !std::isfinite(plane.coefficients[1]) ||
        !std::isfinite(plane.coefficients[2]))
      return std::nullopt;
    std::vector<double> residuals;
    for (std::size_t k = 0; k < ring.level.size(); ++k)
      residuals.push_back(std::abs(ring.level[k] - plane.at(ring.at[k].x - centre.x, ring.at[k].y - centre.y)));
    const double limit = 3.0 * median(residuals) + 2.0;
    for (std::size_t k = 0; k < ring.level.size(); ++k)
      used[k] = residuals[k] <= limit;
  }
  return plane;
}

/// Membership of a pixel of green level `level` where the plate has level `plate`: 0 at the
/// plate, 1 from the full level on.
inline float disc_weight(uchar level, float plate, float scale)
{
  return std::min(std::max((1.0f - static_cast<float>(level) / plate) * scale, 0.0f), 1.0f);
}

/// One pass of the weighted centroid within the blob's ellipse grown by `margin` pixels, over
/// every `row_step`-th row counted from the row of the blob's centre (so that a shifted image
/// sees the same rows).
std::optional<DiscBlob> weighted_centroid(const cv::Mat &image, const DiscBlob &blob, double margin, int row_step,
                                          const ColorMarkerParams &params)
{
  // The whole ring must lie in the image: a plate level fitted to part of it would bias the
  // disc, and requiring it makes a search region that cuts the ring fail (then tracking falls
  // back to the whole frame) instead of answering slightly differently from the full frame.
  const std::vector<cv::Point2d> ring = ellipse_ring(blob, params.ring_scale, 32);
  const Samples ring_samples = sample_green(image, ring);
  if (ring_samples.level.size() != ring.size())
    return std::nullopt;
  const std::optional<PlatePlane> plate = fit_plate_plane(ring_samples, blob.centre);
  if (!plate)
    return std::nullopt;
  std::vector<cv::Point2d> inner = ellipse_ring(blob, 0.5, 12);
  const std::vector<cv::Point2d> core = ellipse_ring(blob, 0.25, 6);
  inner.insert(inner.end(), core.begin(), core.end());
  inner.push_back(blob.centre);
  const Samples disc_samples = sample_green(image, inner);
  if (disc_samples.level.size() < inner.size())
    return std::nullopt;
  const double disc_level = median(disc_samples.level);
  const double contrast = plate->at(0, 0) - disc_level;
  if (contrast < params.min_contrast)
    return std::nullopt;
  // Full weight a little above the disc's median level, so the disc interior's noise and
  // shading saturate at 1 instead of biasing the centroid. Where the edge is counted does not
  // move the centroid: a uniformly grown or shrunk ellipse keeps its centre.
  const double full_level = disc_level + 0.25 * contrast;

  const double grow = 1.0 + margin / std::max(minor_radius(blob.covariance), 1.0);
  const double limit = 4.0 * grow * grow;  // squared Mahalanobis distance; the boundary is at 4
  const cv::Matx22d inverse = blob.covariance.inv();
  const double half_height = std::sqrt(limit * blob.covariance(1, 1));
  const double half_width = std::sqrt(limit * blob.covariance(0, 0));
  const int y0 = static_cast<int>(std::ceil(blob.centre.y - half_height));
  const int y1 = static_cast<int>(std::floor(blob.centre.y + half_height));
  if (blob.centre.x - half_width < 0 || y0 < 0 || blob.centre.x + half_width > image.cols - 1 || y1 > image.rows - 1)
    return std::nullopt;

  // Light is multiplicative: where the plate is brighter by some factor, so is the disc. So the
  // weight is (1 - g / plate) scaled to reach 1 at the full level, with the plate plane's slope
  // in x applied incrementally. Sums per row in float, the fast path; totals in double.
  const float plate_centre = static_cast<float>(plate->at(0, 0));
  const float scale = plate_centre / static_cast<float>(plate_centre - full_level);
  const float slope_x = static_cast<float>(plate->coefficients[1]);
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  const int anchor = static_cast<int>(std::floor(blob.centre.y));
  const int first_row = y0 + ((anchor - y0) % row_step + row_step) % row_step;
  for (int y = first_row; y <= y1; y += row_step) {
    const double dy = y - blob.centre.y;
    // The row's span inside the ellipse: a dx^2 + 2 b dy dx + c dy^2 <= limit.
    const double a = inverse(0, 0), b = inverse(0, 1) * dy;
    const double discriminant = b * b - a * (inverse(1, 1) * dy * dy - limit);
    if (discriminant < 0)
      continue;
    const double root = std::sqrt(discriminant);
    const int xa = static_cast<int>(std::ceil(blob.centre.x + (-b - root) / a));
    const int xb = static_cast<int>(std::floor(blob.centre.x + (-b + root) / a));
    const uchar *green = image.ptr<uchar>(y) + kChannel;
    const float dx0 = static_cast<float>(xa - blob.centre.x);
    const float plate0 = static_cast<float>(plate->at(0, dy));
    // Eight partial sums per row: one running float sum may not be reordered, eight
    // independent ones fill SIMD lanes. Lane = (x - xa) % 8, so a shifted image sums alike.
    constexpr int kLanes = 8;
    float lane_w[kLanes] = {}, lane_x[kLanes] = {}, lane_xx[kLanes] = {};
    int x = xa;
    for (; x + kLanes - 1 <= xb; x += kLanes) {
      for (int l = 0; l < kLanes; ++l) {
        const float dx = dx0 + static_cast<float>(x + l - xa);
        const float w = disc_weight(green[3 * (x + l)], plate0 + slope_x * dx, scale);
        lane_w[l] += w;
        lane_x[l] += w * dx;
        lane_xx[l] += w * dx * dx;
      }
    }
    for (int l = 0; x <= xb; ++x, ++l) {
      const float dx = dx0 + static_cast<float>(x - xa);
      const float w = disc_weight(green[3 * x], plate0 + slope_x * dx, scale);
      lane_w[l] += w;
      lane_x[l] += w * dx;
      lane_xx[l] += w * dx * dx;
    }
    float rw = 0, rx = 0, rxx = 0;
    for (int l = 0; l < kLanes; ++l) {
      rw += lane_w[l];
      rx += lane_x[l];
      rxx += lane_xx[l];
    }
    sw += rw;
    sx += rx;
    sy += rw * dy;
    sxx += rxx;
    sxy += rx * dy;
    syy += rw * dy * dy;
  }
  sw *= row_step;
  sx *= row_step;
  sy *= row_step;
  sxx *= row_step;
  sxy *= row_step;
  syy *= row_step;
  if (sw < params.min_disc_area * 0.5)
    return std::nullopt;
  const double mx = sx / sw, my = sy / sw;
  DiscBlob refined = blob;
  refined.area = sw;
  refined.centre = blob.centre + cv::Point2d(mx, my);
  refined.covariance = cv::Matx22d(sxx / sw - mx * mx, sxy / sw - mx * my, sxy / sw - mx * my, syy / sw - my * my);
  return refined;
}

}  // namespace

std::optional<DiscBlob> refine_disc(const cv::Mat &image, const DiscBlob &coarse, const ColorMarkerParams &params)
{
  // First pass with room for the coarse grid's error, on every second row: it only has to
  // place the second pass, a tight one on every pixel that sees the whole blurred edge and
  // little plate.
  std::optional<DiscBlob> blob = weighted_centroid(image, coarse, params.scan_step + 3.0, 2, params);
  if (blob)
    blob = weighted_centroid(image, *blob, 3.0, 1, params);
  return blob;
}

}  // namespace vservo
