// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/texture/PlateAlignment.h>

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace vservo {
namespace {

/// KLT window (pixels of the reference level): large enough for the printed picture's
/// texture at 250 px, small enough that one window stays nearly planar-affine.
const cv::Size kWindow(21, 21);
/// Reference points keep this distance from the artwork's edge (half a window and more),
/// so that their windows never leave the picture.
constexpr int kEdgeMargin = 12;
/// 150 points: as precise on the real frames as twice as many (`vservo_bench --real`, the
/// texture table of docs/texture_marker.md), at half the KLT work.
constexpr int kMaxPoints = 150;
/// The warped frame extends this fraction of the artwork beyond each edge, so that points
/// can be followed when the estimate is off by a lot (tracking after a fast move).
constexpr double kGridMargin = 0.2;
constexpr double kMinGridFraction = 0.5;
constexpr double kMinGridPx = 200.0;
/// A plate partly out of view is aligned when at least this fraction of its points is in view.
constexpr double kMinPointsInView = 0.4;
/// Local normalisation: box of this side (level pixels) for the local mean and contrast.
constexpr int kNormalisationBox = 31;

/// (I - local mean) / local contrast, stored as 8-bit around 128 in `out`: KLT compares grey
/// values, and the plate's uneven light would otherwise bias every window.
void normalise(const cv::Mat &grey, AlignmentWorkspace::Round &ws, cv::Mat &out)
{
  const cv::Size box(kNormalisationBox, kNormalisationBox);
  cv::blur(grey, ws.mean, box, cv::Point(-1, -1), cv::BORDER_REFLECT);
  cv::subtract(grey, ws.mean, ws.centred, cv::noArray(), CV_16S);
  cv::multiply(ws.centred, ws.centred, ws.squared, 1.0, CV_32F);
  cv::blur(ws.squared, ws.deviation, box, cv::Point(-1, -1), cv::BORDER_REFLECT);
  cv::add(ws.deviation, 25.0, ws.deviation);  // flat areas stay flat instead of amplified noise
  cv::sqrt(ws.deviation, ws.deviation);
  ws.centred.convertTo(ws.ratio, CV_32F);
  cv::divide(ws.ratio, ws.deviation, ws.ratio);
  ws.ratio.convertTo(out, CV_8U, 32.0, 128.0);
}

cv::Matx33d translation(double du, double dv) { return {1, 0, du, 0, 1, dv, 0, 0, 1}; }

/// The coarsest level with as many pixels across as the plate in the frame, or with at least
/// kMinGridFraction of them and kMinGridPx: a grid up to 2x coarser than the frame loses next
/// to nothing when it is large (the KLT windows average many pixels either way), and a large
/// artwork (Klimt, 558 px) seen at 300-550 px is aligned on its 279 px level, at a quarter of
/// the cost of the full one. Small grids would cost precision, so plates under 200 px keep
/// the level at least their size.
std::size_t level_for(const PlateReference &reference, const cv::Matx33d &h)
{
  const double w = reference.artwork_size.width, ht = reference.artwork_size.height;
  std::vector<cv::Point2d> corners{{0, 0}, {w, 0}, {w, ht}, {0, ht}};
  cv::perspectiveTransform(corners, corners, h);
  const cv::Point2d a = corners[0], b = corners[1], c = corners[2], d = corners[3];
  const double across = std::max({cv::norm(b - a), cv::norm(c - d), cv::norm(d - a), cv::norm(c - b)});
  const double needed = std::min(across, std::max(kMinGridFraction * across, kMinGridPx));
  std::size_t level = 0;
  while (level + 1 < reference.levels.size() && reference.levels[level + 1].scale * std::max(w, ht) >= needed)
    ++level;
  return level;
}

/// The frame resampled on a level's pixel grid (possibly extended beyond the artwork).
void warp_frame(const cv::Mat &frame_grey, const cv::Matx33d &grid_to_frame, const cv::Size &grid_size, cv::Mat &out)
{
  cv::warpPerspective(frame_grey, out, cv::Mat(grid_to_frame), grid_size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                      cv::BORDER_REPLICATE);
}

/// Normalised cross-correlation of two images of one size. Written out: cv::matchTemplate
/// computes it through a DFT, made for sliding a template, far slower for one aligned pair.
double correlation(const cv::Mat &a, const cv::Mat &b)
{
  cv::Scalar mean_a, deviation_a, mean_b, deviation_b;
  cv::meanStdDev(a, mean_a, deviation_a);
  cv::meanStdDev(b, mean_b, deviation_b);
  if (deviation_a[0] <= 0.0 || deviation_b[0] <= 0.0)
    return 0.0;
  const double covariance = a.dot(b) / static_cast<double>(a.total()) - mean_a[0] * mean_b[0];
  return covariance / (deviation_a[0] * deviation_b[0]);
}

/// The same over the pixels where `mask` is set.
double masked_correlation(const cv::Mat &a, const cv::Mat &b, const cv::Mat &mask)
{
  cv::Mat fa, fb;
  a.convertTo(fa, CV_64F);
  b.convertTo(fb, CV_64F);
  cv::Scalar mean_a, deviation_a, mean_b, deviation_b;
  cv::meanStdDev(fa, mean_a, deviation_a, mask);
  cv::meanStdDev(fb, mean_b, deviation_b, mask);
  const double count = cv::countNonZero(mask);
  if (deviation_a[0] <= 0.0 || deviation_b[0] <= 0.0 || count <= 0.0)
    return 0.0;
  cv::Mat product;
  cv::multiply(fa - mean_a[0], fb - mean_b[0], product);
  return cv::sum(product.setTo(0, mask == 0))[0] / count / (deviation_a[0] * deviation_b[0]);
}

/// Where the frame warped onto a level's grid by `grid_to_frame` comes from inside the frame
/// (255), or an empty Mat when all of it does.
cv::Mat in_view_mask(const cv::Size &frame_size, const cv::Matx33d &grid_to_frame, const cv::Size &grid_size)
{
  std::vector<cv::Point2d> corners{{0, 0},
                                   {grid_size.width - 1.0, 0},
                                   {grid_size.width - 1.0, grid_size.height - 1.0},
                                   {0, grid_size.height - 1.0}};
  cv::perspectiveTransform(corners, corners, grid_to_frame);
  const bool all_in = std::all_of(corners.begin(), corners.end(), [&](const cv::Point2d &p) {
    return p.x >= 0 && p.y >= 0 && p.x <= frame_size.width - 1 && p.y <= frame_size.height - 1;
  });
  if (all_in)
    return cv::Mat();
  cv::Mat mask;
  cv::warpPerspective(cv::Mat(frame_size, CV_8U, cv::Scalar(255)), mask, cv::Mat(grid_to_frame), grid_size,
                      cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(0));
  return mask;
}

}  // namespace

cv::Matx33d resize_scaling(double scale)
{
  // x_scaled + 0.5 = scale * (x + 0.5): pixel edges scale, pixel centres shift by (scale - 1) / 2.
  const double shift = (scale - 1.0) / 2.0;
  return {scale, 0, shift, 0, scale, shift, 0, 0, 1};
}

PlateReference make_plate_reference(const cv::Mat &reference_grey)
{
  PlateReference reference;
  reference.artwork_size = reference_grey.size();
  for (double scale = 1.0; scale > 1.0 / 64; scale /= 2.0) {
    cv::Mat grey;
    if (scale == 1.0)
      grey = reference_grey;
    else
      cv::resize(reference_grey, grey, cv::Size(), scale, scale, cv::INTER_AREA);
    if (std::min(grey.cols, grey.rows) < 4 * kEdgeMargin + kWindow.width)
      break;
    PlateReference::Level level;
    level.scale = scale;
    AlignmentWorkspace::Round scratch;
    normalise(grey, scratch, level.normalised);
    cv::Mat mask = cv::Mat::zeros(grey.size(), CV_8U);
    mask(cv::Rect(kEdgeMargin, kEdgeMargin, grey.cols - 2 * kEdgeMargin, grey.rows - 2 * kEdgeMargin)) = 255;
    const double spacing = std::max(4.0, std::sqrt(static_cast<double>(grey.total()) / (2.0 * kMaxPoints)));
    cv::goodFeaturesToTrack(level.normalised, level.points, kMaxPoints, 0.01, spacing, mask, 5);
    if (!level.points.empty())
      cv::perspectiveTransform(level.points, level.artwork_points, resize_scaling(scale).inv());
    level.margin = static_cast<int>(std::lround(kGridMargin * std::max(grey.cols, grey.rows)));
    cv::Mat padded;
    cv::copyMakeBorder(level.normalised, padded, level.margin, level.margin, level.margin, level.margin,
                       cv::BORDER_CONSTANT, cv::Scalar(128));
    cv::buildOpticalFlowPyramid(padded, level.padded_pyramid, kWindow, kMaxKltLevels);
    cv::buildOpticalFlowPyramid(level.normalised, level.pyramid, kWindow, 1);
    reference.levels.push_back(std::move(level));
  }
  return reference;
}

namespace {

struct RoundResult {
  cv::Matx33d artwork_to_image;
  int inliers = 0;
};

/// One KLT round on `level`: the frame warped with `h` onto the level's grid (padded by the
/// level's margin when `padded`), the reference points followed with `klt_levels` pyramid
/// levels, the homography re-fitted with RANSAC (`threshold` frame pixels) and LM.
std::optional<RoundResult> klt_round(const cv::Mat &frame_grey, const PlateReference::Level &level,
                                     const cv::Matx33d &h, bool padded, int klt_levels, double threshold,
                                     double min_fraction, AlignmentWorkspace::Round &ws)
{
  const int pad = padded ? level.margin : 0;
  const cv::Size size(level.normalised.cols + 2 * pad, level.normalised.rows + 2 * pad);
  const cv::Matx33d level_to_artwork = resize_scaling(level.scale).inv();
  const cv::Matx33d grid_to_frame = h * level_to_artwork * translation(-pad, -pad);
  RoundResult result;
  warp_frame(frame_grey, grid_to_frame, size, ws.warped);
  normalise(ws.warped, ws, ws.frame_on_grid);
  const int pyramid_levels = std::clamp(klt_levels, 0, padded ? kMaxKltLevels : 1);
  cv::buildOpticalFlowPyramid(ws.frame_on_grid, ws.pyramid, kWindow, pyramid_levels, false);
  // Only the points that the estimate puts inside the frame, by half a window: the warp
  // replicates the frame's border beyond it, where nothing can be followed.
  std::vector<cv::Point2f> start, start_artwork, predicted;
  cv::perspectiveTransform(level.artwork_points, predicted, h);
  const float half_window = static_cast<float>(kWindow.width) / 2.0f;
  for (std::size_t k = 0; k < level.points.size(); ++k) {
    const cv::Point2f &q = predicted[k];
    if (q.x < half_window || q.y < half_window || q.x > frame_grey.cols - 1 - half_window ||
        q.y > frame_grey.rows - 1 - half_window)
      continue;
    start.emplace_back(level.points[k].x + static_cast<float>(pad), level.points[k].y + static_cast<float>(pad));
    start_artwork.push_back(level.artwork_points[k]);
  }
  // A plate partly out of view is followed on what is in view, if that is at least half of it.
  if (static_cast<double>(start.size()) < kMinPointsInView * static_cast<double>(level.points.size()) ||
      start.empty())
    return std::nullopt;
  std::vector<cv::Point2f> tracked;
  std::vector<unsigned char> status;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(padded ? level.padded_pyramid : level.pyramid, ws.pyramid, start, tracked, status, error,
                           kWindow, pyramid_levels,
                           cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.01));
  cv::perspectiveTransform(tracked, tracked, grid_to_frame);
  std::vector<cv::Point2f> from, to;
  for (std::size_t k = 0; k < tracked.size(); ++k) {
    if (status[k]) {
      from.push_back(start_artwork[k]);
      to.push_back(tracked[k]);
    }
  }
  const double needed = std::max(8.0, min_fraction * static_cast<double>(start.size()));
  if (static_cast<double>(from.size()) < needed)
    return std::nullopt;
  cv::Mat mask;
  // 200 iterations find a 50 % inlier set (the least accepted) with 99.9 % confidence.
  const cv::Mat fitted = cv::findHomography(from, to, cv::RANSAC, threshold, mask, 200, 0.999);
  if (fitted.empty())
    return std::nullopt;
  result.inliers = cv::countNonZero(mask);
  if (result.inliers < needed)
    return std::nullopt;
  result.artwork_to_image = cv::Matx33d(fitted);
  for (const double v : result.artwork_to_image.val)
    if (!std::isfinite(v))
      return std::nullopt;
  return result;
}

}  // namespace

std::optional<PlateAlignment> align_plate(const cv::Mat &frame_grey, const PlateReference &reference,
                                          const cv::Matx33d &initial, const AlignmentSettings &settings,
                                          AlignmentWorkspace &workspace)
{
  if (reference.levels.empty())
    return std::nullopt;
  const std::size_t fine = std::min(level_for(reference, initial) + static_cast<std::size_t>(std::max(0, settings.coarser_levels)),
                                    reference.levels.size() - 1);
  const std::size_t coarse = std::min(fine + 1, reference.levels.size() - 1);
  // Coarse to fine: the half-resolution round on the padded grid absorbs the estimate's
  // error (4x less area to warp and normalise), the full-resolution round on the
  // artwork's own grid fixes the sub-pixel position; its warped frame also serves the
  // photometric check.
  const int coarse_levels = std::max(1, settings.klt_levels - (coarse > fine ? 1 : 0));
  const std::optional<RoundResult> first =
      klt_round(frame_grey, reference.levels[coarse], initial, true, coarse_levels, 2.0, settings.min_inlier_fraction,
                workspace.coarse);
  if (!first)
    return std::nullopt;
  const PlateReference::Level &level = reference.levels[fine];
  const std::optional<RoundResult> second = klt_round(frame_grey, level, first->artwork_to_image, false, 1, 1.0,
                                                      settings.min_inlier_fraction, workspace.fine);
  if (!second)
    return std::nullopt;
  const cv::Matx33d grid_to_frame = second->artwork_to_image * resize_scaling(level.scale).inv();
  const cv::Mat mask = in_view_mask(frame_grey.size(), grid_to_frame, level.normalised.size());
  // The photometric check on the fine round's warp (from the first round's homography, which
  // differs from the final one by a fraction of a pixel).
  const double ncc = mask.empty() ? correlation(workspace.fine.frame_on_grid, level.normalised)
                                  : masked_correlation(workspace.fine.frame_on_grid, level.normalised, mask);
  return PlateAlignment{second->artwork_to_image, ncc, second->inliers};
}

}  // namespace vservo
