// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/color/ColorMarkerDetector.h>

#include <algorithm>
#include <functional>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/features/color/ColorMarkerModel.h>
#include <vservo/features/color/ColorSegmentation.h>
#include <vservo/features/color/DiscCentre.h>

namespace vservo {
namespace {

// More candidates than this of one colour means a scene full of look-alikes; the search over
// combinations stays small (at most 4 * C(8,3) = 224 quadruples).
constexpr std::size_t kMaxCandidates = 8;
// The three-disc search, tried when no four discs pass, on this many largest of each colour.
constexpr std::size_t kMaxTripleCandidates = 5;
// A disc may lie this far (px) from where the other three put it: the three-disc model's
// error on clean views is a few tenths of a pixel; a disc an occluder cut or a look-alike
// moves by more.
constexpr double kMaxLeaveOneOutPx = 2.0;
// Appearance: of the samples whose colour is a marker class, at most this fraction another
// class than the artwork's (an occluder may have a marker colour); of each disc's samples in
// the image, at most kMaxDiscDisagreement; of the samples in the image, at least
// kMinAgreement the artwork's (an occluder over a quarter of the plate and blur leave more).
constexpr double kMaxDisagreement = 0.15;
constexpr double kMaxDiscDisagreement = 0.25;
constexpr double kMinAgreement = 0.6;
// Two fits that both pass and put a point this far (px) apart: the image does not decide.
constexpr double kAmbiguousPx = 2.0;

/// Coarse checks on four blobs before any full-resolution work: similar sizes, and the spacing
/// of the discs relative to their size that the artwork has (2.97 radii), within the
/// distortion perspective can cause.
bool plausible_quadruple(const std::array<DiscBlob, 4> &discs, const std::array<int, 4> &order,
                         const ColorMarkerParams &p)
{
  double smallest = discs[0].area, largest = discs[0].area;
  double radius_sum = 0.0;
  for (const DiscBlob &d : discs) {
    smallest = std::min(smallest, d.area);
    largest = std::max(largest, d.area);
    radius_sum += std::sqrt(d.area / CV_PI);
  }
  if (largest > p.max_area_ratio * smallest)
    return false;
  double side_sum = 0.0;
  for (int k = 0; k < 4; ++k)
    side_sum += cv::norm(discs[order[(k + 1) % 4]].centre - discs[order[k]].centre);
  const double spacing_ratio = side_sum / radius_sum;
  return spacing_ratio >= p.min_spacing_ratio && spacing_ratio <= p.max_spacing_ratio;
}

/// Each disc's measured area / the area the fitted homography predicts for it.
std::array<double, 4> area_ratios(const std::array<DiscBlob, 4> &ordered, const color_marker::MarkerFit &fit)
{
  std::array<double, 4> ratios{};
  for (int k = 0; k < 4; ++k)
    ratios[k] = ordered[k].area / color_marker::project_circle(fit.artwork_to_image, color_marker::kArtworkPoints[k],
                                                             color_marker::kDiscRadius)
                                      .area;
  return ratios;
}

/// How far the measured disc areas are from those the fitted homography predicts (0 = exact);
/// a marker-like arrangement of unrelated blobs does not agree with one plane. Infinity when
/// the discs disagree among themselves by more than params.max_area_spread (one disc partly hidden).
double area_mismatch(const std::array<DiscBlob, 4> &ordered, const color_marker::MarkerFit &fit,
                     const ColorMarkerParams &params)
{
  const std::array<double, 4> ratios = area_ratios(ordered, fit);
  const auto [smallest, largest] = std::minmax_element(ratios.begin(), ratios.end());
  if (*largest > params.max_area_spread * *smallest)
    return INFINITY;
  return std::max(std::abs(*smallest - 1.0), std::abs(*largest - 1.0));
}

std::vector<std::size_t> largest_of_color(const std::vector<DiscBlob> &blobs, DiscColor color)
{
  std::vector<std::size_t> indices;
  for (std::size_t k = 0; k < blobs.size(); ++k)
    if (blobs[k].color == color)
      indices.push_back(k);
  std::sort(indices.begin(), indices.end(), [&](std::size_t a, std::size_t b) { return blobs[a].area > blobs[b].area; });
  if (indices.size() > kMaxCandidates)
    indices.resize(kMaxCandidates);
  return indices;
}

}  // namespace

ColorMarkerDetector::ColorMarkerDetector(const ColorMarkerParams &params) : params_(params) { validate(params_); }

namespace {

/// How well a fit's appearance passes (higher is better), or nullopt when it fails.
std::optional<double> appearance_quality(const cv::Mat &image, const color_marker::MarkerFit &fit,
                                         const ColorClassifier &classify)
{
  const color_marker::AppearanceScore a = color_marker::appearance(image, fit.artwork_to_image, classify);
  const int known = a.agree + a.disagree, in_view = known + a.unknown;
  if (known == 0 || a.disagree > kMaxDisagreement * known || a.agree < kMinAgreement * in_view)
    return std::nullopt;
  // A disc where the plate or another disc colour shows: the fit put a disc where there is none.
  for (int k = 0; k < 4; ++k)
    if (a.disc_disagree[k] > kMaxDiscDisagreement * a.disc_samples[k])
      return std::nullopt;
  return static_cast<double>(a.agree) - 4.0 * a.disagree;
}

double largest_point_distance(const color_marker::MarkerFit &a, const color_marker::MarkerFit &b)
{
  double d = 0.0;
  for (int k = 0; k < 4; ++k)
    d = std::max(d, cv::norm(a.points[k] - b.points[k]));
  return d;
}

/// The artwork discs three measured discs may be, in clockwise image order: the red one is
/// p1; blue ones any three (or two, with red) of p2..p4 that keep the clockwise order.
std::vector<std::array<int, 3>> triple_assignments(const std::array<DiscBlob, 3> &discs)
{
  const cv::Point2d a = discs[1].centre - discs[0].centre, b = discs[2].centre - discs[0].centre;
  const bool clockwise = a.x * b.y - a.y * b.x > 0.0;
  std::vector<std::array<int, 3>> out;
  const bool red_first = discs[0].color == DiscColor::red;
  for (int i = red_first ? 0 : 1; i <= (red_first ? 0 : 3); ++i)
    for (int j = 1; j <= 3; ++j)
      for (int k = 1; k <= 3; ++k) {
        if (i == j || j == k || i == k)
          continue;
        // The artwork's indices run clockwise; a triple keeps their cyclic order or reverses it.
        const cv::Point2d A = color_marker::kArtworkPoints[i], B = color_marker::kArtworkPoints[j],
                          C = color_marker::kArtworkPoints[k];
        const cv::Point2d ab = B - A, ac = C - A;
        if ((ab.x * ac.y - ab.y * ac.x > 0.0) == clockwise)
          out.push_back({i, j, k});
      }
  return out;
}

/// The fit as a detection, or "not found" when less than half of the plate is in view.
MarkerDetection reported(const color_marker::MarkerFit &fit, const cv::Size &image_size)
{
  if (color_marker::plate_fraction_in_view(fit.artwork_to_image, image_size) < kMinPlateShareInView)
    return MarkerDetection::not_found(not_found_reason::kOutOfView);
  return found_detection(fit.points, fit.centre, fit.artwork_to_image, image_size);
}

/// The best fit of three discs that passes the appearance check, unless another one that
/// passes puts the points elsewhere. `reason` is the four-disc search's.
MarkerDetection three_disc_search(const cv::Mat &image, const std::vector<DiscBlob> &blobs,
                                  const std::function<const std::optional<DiscBlob> &(std::size_t)> &refine,
                                  const char *reason, const ColorMarkerParams &params)
{
  std::vector<DiscBlob> discs;
  for (const DiscColor color : {DiscColor::red, DiscColor::blue}) {
    std::vector<std::size_t> picked = largest_of_color(blobs, color);
    if (picked.size() > kMaxTripleCandidates)
      picked.resize(kMaxTripleCandidates);
    for (const std::size_t k : picked)
      if (const std::optional<DiscBlob> &disc = refine(k))
        discs.push_back(*disc);
  }
  const ColorClassifier classify(params);
  std::optional<color_marker::MarkerFit> best, runner_up;
  double best_quality = -INFINITY, runner_up_quality = -INFINITY;
  bool candidate = false;
  for (std::size_t a = 0; a < discs.size(); ++a)
    for (std::size_t b = 0; b < discs.size(); ++b)
      for (std::size_t c = b + 1; c < discs.size(); ++c) {
        if (b == a || c == a || (discs[a].color != DiscColor::red && (b < a || c < a)))
          continue;  // red first when there is one; three blues once each
        if (discs[b].color == DiscColor::red || discs[c].color == DiscColor::red)
          continue;
        const std::array<DiscBlob, 3> triple{discs[a], discs[b], discs[c]};
        const auto [smallest, largest] = std::minmax({triple[0].area, triple[1].area, triple[2].area});
        if (largest > params.max_area_ratio * smallest)
          continue;
        for (const std::array<int, 3> &assigned : triple_assignments(triple)) {
          const std::optional<color_marker::MarkerFit> fit = color_marker::fit_three_discs(
              {{{triple[0], assigned[0]}, {triple[1], assigned[1]}, {triple[2], assigned[2]}}},
              params.perspective_correction);
          if (!fit)
            continue;
          // Each disc's area as the model predicts it: the three agree with one plane only
          // through the perspective they fixed, so this checks their size against their spacing.
          bool sizes_fit = true;
          for (int k = 0; k < 3 && sizes_fit; ++k) {
            const double predicted = color_marker::project_circle(fit->artwork_to_image,
                                                                  color_marker::kArtworkPoints[assigned[k]],
                                                                  color_marker::kDiscRadius)
                                         .area;
            sizes_fit = std::abs(triple[k].area / predicted - 1.0) < params.area_tolerance;
          }
          if (!sizes_fit || !color_marker::plausible_plate(fit->artwork_to_image))
            continue;
          candidate = true;
          // The three discs fix the perspective too loosely for the points: the plate's corners
          // pin it down, and the fit must hold for discs and corners together.
          const std::optional<color_marker::MarkerFit> refined = color_marker::refine_with_plate_corners(
              image, *fit, {{triple[0], assigned[0]}, {triple[1], assigned[1]}, {triple[2], assigned[2]}}, classify,
              params.perspective_correction);
          if (!refined || !color_marker::plausible_plate(refined->artwork_to_image))
            continue;
          const std::optional<double> quality = appearance_quality(image, *refined, classify);
          if (!quality)
            continue;
          if (best && largest_point_distance(*best, *refined) < kAmbiguousPx) {
            if (*quality > best_quality) {
              best = refined;
              best_quality = *quality;
            }
            continue;
          }
          if (*quality > best_quality) {
            runner_up = best;
            runner_up_quality = best_quality;
            best = refined;
            best_quality = *quality;
          } else if (*quality > runner_up_quality) {
            runner_up = refined;
            runner_up_quality = *quality;
          }
        }
      }
  if (best && !runner_up)
    return reported(*best, image.size());
  if (best)
    return MarkerDetection::not_found(not_found_reason::kAppearance);
  return MarkerDetection::not_found(candidate && reason == not_found_reason::kNoCandidate ? not_found_reason::kAppearance
                                                                                         : reason);
}

}  // namespace

MarkerDetection ColorMarkerDetector::detect(const cv::Mat &image)
{
  if (image.type() != CV_8UC3 || image.empty())
    return MarkerDetection::not_found(not_found_reason::kImageType);
  const std::vector<DiscBlob> blobs = find_disc_blobs(image, params_);
  const std::vector<std::size_t> reds = largest_of_color(blobs, DiscColor::red);
  const std::vector<std::size_t> blues = largest_of_color(blobs, DiscColor::blue);
  const ColorClassifier classify(params_);

  // Sub-pixel refinement is the expensive step: done at most once per blob.
  std::map<std::size_t, std::optional<DiscBlob>> refined;
  const auto refine = [&](std::size_t k) -> const std::optional<DiscBlob> & {
    auto found = refined.find(k);
    if (found == refined.end())
      found = refined.emplace(k, refine_disc(image, blobs[k], params_)).first;
    return found->second;
  };

  std::optional<color_marker::MarkerFit> best;
  std::array<DiscBlob, 4> best_discs;
  double best_mismatch = params_.area_tolerance;
  for (const std::size_t r : reds)
    for (std::size_t i = 0; i < blues.size(); ++i)
      for (std::size_t j = i + 1; j < blues.size(); ++j)
        for (std::size_t l = j + 1; l < blues.size(); ++l) {
          const std::array<std::size_t, 4> picked{r, blues[i], blues[j], blues[l]};
          const std::array<DiscBlob, 4> coarse{blobs[picked[0]], blobs[picked[1]], blobs[picked[2]], blobs[picked[3]]};
          const std::optional<std::array<int, 4>> order = color_marker::clockwise_order(
              {coarse[0].centre, coarse[1].centre, coarse[2].centre, coarse[3].centre}, 0);
          if (!order || !plausible_quadruple(coarse, *order, params_))
            continue;
          std::array<DiscBlob, 4> ordered;
          bool all_refined = true;
          for (int k = 0; k < 4 && all_refined; ++k) {
            const std::optional<DiscBlob> &disc = refine(picked[(*order)[k]]);
            all_refined = disc.has_value();
            if (disc)
              ordered[k] = *disc;
          }
          if (!all_refined)
            continue;
          // The refined centres must still be in the order the coarse ones were.
          const std::optional<std::array<int, 4>> refined_order = color_marker::clockwise_order(
              {ordered[0].centre, ordered[1].centre, ordered[2].centre, ordered[3].centre}, 0);
          if (!refined_order || *refined_order != std::array<int, 4>{0, 1, 2, 3})
            continue;
          const std::optional<color_marker::MarkerFit> fit = color_marker::fit_marker(
              {ordered[0].centre, ordered[1].centre, ordered[2].centre, ordered[3].centre},
              params_.perspective_correction);
          if (!fit)
            continue;
          const double mismatch = area_mismatch(ordered, *fit, params_);
          if (mismatch < best_mismatch) {
            best_mismatch = mismatch;
            best = fit;
            best_discs = ordered;
          }
        }
  const char *reason = not_found_reason::kNoCandidate;
  if (best) {
    // Four discs fit any homography exactly; the fifth and later checks are the discs against
    // the plane of the other three, and the image against the artwork.
    // The check models the ellipse centres' perspective bias whether or not the points do.
    if (color_marker::leave_one_out_residual(best_discs, true) > kMaxLeaveOneOutPx)
      reason = not_found_reason::kModelResidual;
    else if (!appearance_quality(image, *best, classify))
      reason = not_found_reason::kAppearance;
    else
      return reported(*best, image.size());
  }
  return three_disc_search(image, blobs, refine, reason, params_);
}

}  // namespace vservo
