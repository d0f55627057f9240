// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/StripeRefinement.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <vservo/core/Statistics.h>
#include <vservo/features/linegrid/LineGridGeometry.h>
#include <vservo/features/linegrid/WeightedScatter.h>

namespace vservo {
namespace {

constexpr double kStep = 0.5;            // profile sampling step, image px
constexpr double kBeyondCorners = 20.0;  // the fit extends this far (artwork px) past the reference corners
constexpr double kBorderClearance = 8.0; // and stays this far from the artwork's border

// Where the profile crosses `level` nearest to sample index `start`, interpolated linearly;
// `dark_inside` says on which side of the crossing (+1: higher indices) the darker grey lies.
std::optional<double> level_crossing(const std::vector<double> &grey, int start, double level, int dark_inside)
{
  const int n = static_cast<int>(grey.size());
  // Walk towards the bright side while still dark, towards the dark side while still bright.
  const int step = grey[start] < level ? -dark_inside : dark_inside;
  for (int k = start; k >= 0 && k < n && k + step >= 0 && k + step < n; k += step) {
    const double g0 = grey[k], g1 = grey[k + step];
    if ((g0 - level) * (g1 - level) <= 0.0 && g0 != g1)
      return k + step * (level - g0) / (g1 - g0);
  }
  return std::nullopt;
}

// The index of the strongest derivative of sign `sign` (-1: bright -> dark) among samples
// [first, last] of the profile, or -1 when weaker than min_gradient or when it is no peak of
// the derivative (at the window's end and still rising outwards: the edge lies beyond the
// window). A peak at the window's end is kept: a camera response far from linear (gamma) or
// ink spread moves the derivative's peak off the artwork's edge by a pixel or more.
int strongest_edge(const std::vector<double> &grey, int first, int last, int sign, double min_gradient)
{
  const int n = static_cast<int>(grey.size());
  const auto derivative = [&](int k) { return sign * (grey[k + 1] - grey[k - 1]) / (2.0 * kStep); };
  first = std::max(first, 1);
  last = std::min(last, n - 2);
  int best = -1;
  double best_value = min_gradient;
  for (int k = first; k <= last; ++k) {
    const double d = derivative(k);
    if (d >= best_value) {
      best_value = d;
      best = k;
    }
  }
  if (best < 2 || best > n - 3)
    return -1;
  return derivative(best - 1) <= best_value && derivative(best + 1) <= best_value ? best : -1;
}

double max_over(const std::vector<double> &grey, int first, int last)
{
  first = std::max(first, 0);
  last = std::min(last, static_cast<int>(grey.size()) - 1);
  double m = 0.0;
  for (int k = first; k <= last; ++k)
    m = std::max(m, grey[k]);
  return m;
}

// One cut across the stripe: the centreline's offset along s.normal, or nullopt. The edges are
// first found as derivative extrema, then placed where the profile crosses half-way between
// the stripe's darkest grey and the plate beside that edge. The half-level is what an
// intensity model sees; the derivative extremum moves with the blur's asymmetry (up to
// 0.4 px on the real frames' right-hand edges).
std::optional<double> cut_centre(const GreySampler &image, const StripeSection &s, double search, double min_gradient,
                                 std::vector<double> &grey)
{
  constexpr double kPlateNear = 1.5, kPlateFar = 4.0;  // where the plate's grey is read, px beyond an edge
  const double lo = s.left - search - kPlateFar - 1.0;
  const int n = static_cast<int>(std::ceil((s.right + search + kPlateFar + 1.0 - lo) / kStep)) + 1;
  grey.resize(n);
  for (int k = 0; k < n; ++k) {
    const cv::Point2d p = s.center + (lo + k * kStep) * s.normal;
    if (!image.inside(p))
      return std::nullopt;
    grey[k] = image.at(p);
  }
  const auto index = [&](double u) { return static_cast<int>(std::lround((u - lo) / kStep)); };
  const int left = strongest_edge(grey, index(s.left - search), index(s.left + search), -1, min_gradient);
  const int right = strongest_edge(grey, index(s.right - search), index(s.right + search), +1, min_gradient);
  if (left < 0 || right <= left)
    return std::nullopt;
  const double dark = *std::min_element(grey.begin() + left, grey.begin() + right + 1);
  const int near = static_cast<int>(kPlateNear / kStep), far = static_cast<int>(kPlateFar / kStep);
  const double plate_left = max_over(grey, left - far, left - near);
  const double plate_right = max_over(grey, right + near, right + far);
  const std::optional<double> left_edge = level_crossing(grey, left, 0.5 * (plate_left + dark), +1);
  const std::optional<double> right_edge = level_crossing(grey, right, 0.5 * (plate_right + dark), -1);
  if (!left_edge || !right_edge || *right_edge <= *left_edge)
    return std::nullopt;
  const double u_left = lo + *left_edge * kStep, u_right = lo + *right_edge * kStep;
  const double width = u_right - u_left, expected = s.right - s.left;
  if (width < 0.25 * expected - 1.0 || width > 2.0 * expected + 2.0)
    return std::nullopt;
  // The centreline divides the edges in the ratio the homography predicts: under perspective
  // the image of a wide bar's centreline is not the midpoint of its edges.
  return u_left + width * (-s.left) / expected;
}

ImageLine line_through(const cv::Point2d &point, const cv::Point2d &direction)
{
  const double a = -direction.y, b = direction.x;
  return ImageLine(a, b, -(a * point.x + b * point.y));
}

// Signed distance of p from a line with unit normal (a, b).
double signed_distance(const ImageLine &line, const cv::Point2f &p) { return line[0] * p.x + line[1] * p.y + line[2]; }

// Weighted least-squares line (weights empty: all 1); nullopt when no weight is positive.
std::optional<ImageLine> weighted_fit(const std::vector<cv::Point2f> &points, const std::vector<double> &weights)
{
  WeightedScatter scatter;
  for (std::size_t i = 0; i < points.size(); ++i)
    scatter.add(points[i].x, points[i].y, weights.empty() ? 1.0 : weights[i]);
  if (scatter.empty())
    return std::nullopt;
  return line_through(scatter.mean(), scatter.axis());
}

// The Huber M-estimate of the line (residuals beyond kHuberScale px weigh c / |r|), by
// iteratively reweighted least squares. The Huber loss is convex, so the iteration from the
// least-squares line needs no restarts; cv::fitLine's DIST_HUBER took 40-80 us per stripe here,
// this takes a few.
std::optional<ImageLine> huber_fit(const std::vector<cv::Point2f> &points)
{
  constexpr double kHuberScale = 1.345;  // px, cv::fitLine's default for DIST_HUBER
  constexpr int kMaxIterations = 30;
  constexpr double kSettled = 1e-4;  // px change of every residual
  std::optional<ImageLine> line = weighted_fit(points, {});
  std::vector<double> weights(points.size());
  for (int iteration = 0; line && iteration < kMaxIterations; ++iteration) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double r = std::abs(signed_distance(*line, points[i]));
      weights[i] = r <= kHuberScale ? 1.0 : kHuberScale / r;
    }
    std::optional<ImageLine> next = weighted_fit(points, weights);
    if (!next)
      return line;
    if ((*next)[0] * (*line)[0] + (*next)[1] * (*line)[1] < 0.0)
      *next = -*next;  // the same orientation, so that residuals compare
    double change = 0.0;
    for (const cv::Point2f &p : points)
      change = std::max(change, std::abs(signed_distance(*next, p) - signed_distance(*line, p)));
    line = next;
    if (change < kSettled)
      break;
  }
  return line;
}

// The points within four robust standard deviations (at least 0.3 px) of the line.
std::vector<cv::Point2f> near_line(const std::vector<cv::Point2f> &points, const ImageLine &line)
{
  std::vector<double> residuals;
  for (const cv::Point2f &p : points)
    residuals.push_back(std::abs(signed_distance(line, p)));
  const double limit = std::max(0.3, 4.0 * 1.4826 * median(residuals));
  std::vector<cv::Point2f> inliers;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (residuals[i] <= limit)
      inliers.push_back(points[i]);
  return inliers;
}

// The centreline's offsets along s.normal of the cuts from their ink centroids (ink_cuts), or
// nullopt where a cut has none. A first round reads each cut within its `reaches`; the second
// re-reads each within three quarters of the median spread (blur's reach) around the first
// centroid, re-centred: the less plate a cut holds, the less noise its centroid takes in.
std::vector<std::optional<double>> ink_centres(const GreySampler &image, const std::vector<StripeSection> &cuts,
                                               const std::vector<double> &reaches, const LineGridParams &params,
                                               std::vector<double> &scratch)
{
  constexpr int kCentringRounds = 3;
  // A cut whose plate is off the line's median plate by more than this share reads an occluder.
  constexpr double kPlateTolerance = 0.2;
  std::vector<std::optional<StripeInk>> first(cuts.size());
  // A cut's ink may differ from the line's median by this share: more is a stripe partly hidden
  // (its centroid moves towards the visible part) or an occluder's edge taken in.
  constexpr double kInkTolerance = 0.3;
  std::vector<double> spreads, plates, fractions(cuts.size(), 0.0), kept;
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    first[k] = cut_ink(image, cuts[k], 0.5 * (cuts[k].left + cuts[k].right), reaches[k], scratch);
    // Too little or too much ink for this stripe: an occluder's edge or the occluder itself.
    fractions[k] = first[k] ? first[k]->ink_width / std::max(cuts[k].right - cuts[k].left, 1e-6) : 0.0;
    if (fractions[k] < params.min_ink_fraction || fractions[k] > params.max_ink_fraction)
      first[k].reset();
    if (first[k]) {
      spreads.push_back(first[k]->spread());
      plates.push_back(first[k]->plate);
      kept.push_back(fractions[k]);
    }
  }
  std::vector<std::optional<double>> centres(cuts.size());
  if (spreads.empty())
    return centres;
  const double spread = median(spreads), plate = median(plates), fraction = median(kept);
  for (std::size_t k = 0; k < cuts.size(); ++k)
    if (first[k] && (std::abs(first[k]->plate - plate) > kPlateTolerance * plate ||
                     std::abs(fractions[k] - fraction) > kInkTolerance * fraction))
      first[k].reset();
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    if (!first[k])
      continue;
    const StripeSection &s = cuts[k];
    const double narrow = std::min(reaches[k], 0.5 * (s.right - s.left) + 0.75 * spread + 1.5);
    const std::optional<StripeInk> ink = centred_ink(image, s, first[k]->centroid, narrow, kCentringRounds, scratch);
    // The ink of a wide bar is centred on the midpoint of its image edges, its centreline is
    // where the homography puts it between them.
    if (ink)
      centres[k] = ink->centroid - 0.5 * (s.left + s.right);
  }
  return centres;
}

}  // namespace

std::optional<ImageLine> refine_stripe(const GreySampler &image, const LineGridMarker &marker, int index,
                                       const cv::Matx33d &H, double search, double spacing,
                                       const LineGridParams &params, StripeReading reading)
{
  const Stripe &stripe = marker.stripes[index];
  double begin = 0.0, end = 0.0;
  reference_span(marker, stripe, begin, end);
  begin = std::max(begin - kBeyondCorners, marker.line_begin + kBorderClearance);
  end = std::min(end + kBeyondCorners, marker.line_end - kBorderClearance);
  const double image_length = cv::norm(apply_homography(H, stripe_point(stripe, 0.0, end)) -
                                       apply_homography(H, stripe_point(stripe, 0.0, begin)));
  // cuts + 1 profiles, at most params.max_profiles.
  const int cuts = std::clamp(static_cast<int>(image_length / spacing), 2, params.max_profiles - 1);

  std::vector<cv::Point2f> midpoints;
  std::vector<double> scratch;
  // A wide stripe keeps its edges under blur (two step edges, not a spread-out line), and its
  // ink centroid moves when an occluder hides part of its width: it is read by its edges always.
  const bool ink = reading == StripeReading::ink && !is_wide(stripe);
  const double gap = half_gap(marker, stripe);
  std::vector<StripeSection> sections;
  std::vector<double> reaches;
  for (int k = 0; k <= cuts; ++k) {
    const double along = begin + (end - begin) * k / cuts;
    const double scale = std::max(local_scale(H, stripe_point(stripe, 0.0, along)), 1e-6);
    const StripeSection s = stripe_section(H, stripe, along);
    const double half_width = 0.5 * (s.right - s.left);
    // The ink reading reaches beyond the search by the blur, never past halfway to the next
    // parallel stripe, and keeps that far from crossings.
    const double cut_reach =
        ink ? std::min(half_width + search + params.max_blur_px, std::max(half_width + 1.0, gap * scale)) : search;
    if (near_crossing(marker, stripe, along, (cut_reach + 2.0) / scale))
      continue;
    sections.push_back(s);
    reaches.push_back(cut_reach);
  }
  const int usable = static_cast<int>(sections.size());
  if (ink) {
    const std::vector<std::optional<double>> centres = ink_centres(image, sections, reaches, params, scratch);
    for (std::size_t k = 0; k < sections.size(); ++k)
      if (centres[k]) {
        const cv::Point2d mid = sections[k].center + *centres[k] * sections[k].normal;
        midpoints.emplace_back(static_cast<float>(mid.x), static_cast<float>(mid.y));
      }
  } else {
    for (const StripeSection &s : sections) {
      const std::optional<double> centre = cut_centre(image, s, search, params.min_edge_gradient, scratch);
      if (!centre)
        continue;
      const cv::Point2d mid = s.center + *centre * s.normal;
      midpoints.emplace_back(static_cast<float>(mid.x), static_cast<float>(mid.y));
    }
  }
  if (usable == 0 || midpoints.size() < 4 ||
      static_cast<double>(midpoints.size()) < params.min_profile_fraction * usable)
    return std::nullopt;

  // Huber fit, then a least-squares fit to the cuts near it (a crossing cable or a glare spot
  // moves single midpoints far off).
  const std::optional<ImageLine> robust = huber_fit(midpoints);
  if (!robust)
    return std::nullopt;
  const std::vector<cv::Point2f> inliers = near_line(midpoints, *robust);
  if (inliers.size() < 4)
    return std::nullopt;
  return weighted_fit(inliers, {});
}

std::optional<cv::Point2d> intersect(const ImageLine &a, const ImageLine &b)
{
  const cv::Vec3d p = a.cross(b);
  if (std::abs(p[2]) < 1e-9)
    return std::nullopt;
  return cv::Point2d(p[0] / p[2], p[1] / p[2]);
}

}  // namespace vservo
