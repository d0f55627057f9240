// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/LineGridDetector.h>

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <vservo/features/linegrid/GreySampler.h>
#include <vservo/features/linegrid/LineGridAppearance.h>
#include <vservo/features/linegrid/LineGridGeometry.h>
#include <vservo/features/linegrid/StripeCandidates.h>
#include <vservo/features/linegrid/StripeInk.h>
#include <vservo/features/linegrid/StripeQuads.h>
#include <vservo/features/linegrid/StripeRefinement.h>

namespace vservo {
namespace {

std::vector<cv::Point2f> to_float(const std::array<cv::Point2d, 4> &points)
{
  std::vector<cv::Point2f> out;
  for (const cv::Point2d &p : points)
    out.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  return out;
}

cv::Matx33d homography(const std::array<cv::Point2d, 4> &artwork, const std::array<cv::Point2d, 4> &image)
{
  return cv::Matx33d(cv::getPerspectiveTransform(to_float(artwork), to_float(image), cv::DECOMP_LU));
}

// Coarse hypotheses that pass the appearance test but whose refinement fails are tried in
// order of score; more than a few means the frame is too ambiguous to trust anyway.
constexpr std::size_t kMaxRefinedHypotheses = 4;

bool finite_inside(const cv::Point2d &p, const cv::Size &size)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0.0 && p.y >= 0.0 && p.x <= size.width - 1.0 &&
         p.y <= size.height - 1.0;
}

}  // namespace

LineGridDetector::LineGridDetector(LineGridMarker marker, LineGridParams params)
    : marker_(std::move(marker)), params_(params)
{
  validate(params_);
  for (int k = 0; k < 4; ++k)
    if (is_wide(marker_.side_stripe(k)) && params_.wide_search_level == 0)
      throw std::invalid_argument("marker '" + marker_.name + "' has a wide reference stripe: wide_search_level must be > 0");
}

std::vector<cv::Matx33d> LineGridDetector::coarse_homographies(const cv::Mat &grey, const GreySampler &sampler,
                                                               StripeReading reading)
{
  const std::array<cv::Point2d, 4> artwork = marker_.reference_points();
  const std::vector<StripeCandidate> candidates = reading == StripeReading::edges
                                                      ? find_stripe_candidates(grey, params_, search_buffers_)
                                                      : find_robust_stripe_candidates(grey, params_, search_buffers_);
  std::vector<std::pair<double, cv::Matx33d>> passed;
  int wide_sides = 0;
  for (int k = 0; k < 4; ++k)
    wide_sides += is_wide(marker_.side_stripe(k)) ? 1 : 0;
  // The robust pass also pairs candidates whose crossing an occluder hides.
  const bool occluders = tolerates_occluders(reading);
  const double corner_reach = occluders ? params_.max_hidden_corner_gap : 0.0;
  for (const StripeQuad &quad : stripe_quads(candidates, grey.size(), params_, wide_sides, corner_reach))
    for (int rotation = 0; rotation < 4; ++rotation) {
      // A wide candidate must be where the artwork has its wide stripe.
      bool widths_match = true;
      std::array<cv::Point2d, 4> corners;
      for (int k = 0; k < 4; ++k) {
        corners[k] = quad.corners[(k + rotation) % 4];
        widths_match = widths_match && quad.wide_side[(k + rotation) % 4] == is_wide(marker_.side_stripe(k));
      }
      if (!widths_match)
        continue;
      const cv::Matx33d H = homography(artwork, corners);
      const double score = appearance_score(sampler, marker_, H, params_, params_.verify_window, reading, occluders);
      if (score > 0.0)
        passed.emplace_back(score, H);
    }
  std::sort(passed.begin(), passed.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
  std::vector<cv::Matx33d> best;
  for (std::size_t k = 0; k < passed.size() && k < kMaxRefinedHypotheses; ++k)
    best.push_back(passed[k].second);
  return best;
}

std::optional<std::array<cv::Point2d, 4>> LineGridDetector::refinement_pass(const GreySampler &sampler,
                                                                           const cv::Matx33d &H, double search,
                                                                           double width_share, double spacing,
                                                                           StripeReading reading) const
{
  std::array<ImageLine, 4> lines;
  for (int k = 0; k < 4; ++k) {
    const int index = marker_.reference_stripes[k];
    const Stripe &stripe = marker_.stripes[index];
    const cv::Point2d middle = marker_.center();
    const double width = stripe.width * local_scale(H, stripe_point(stripe, 0.0, stripe.vertical ? middle.y : middle.x));
    const std::optional<ImageLine> line =
        refine_stripe(sampler, marker_, index, H, search + width_share * width, spacing, params_, reading);
    if (!line)
      return std::nullopt;
    lines[k] = *line;
  }
  // Reference stripes: left, top, right, bottom; p1 = left x top, p2 = right x top, ...
  const std::array<std::pair<int, int>, 4> corner_lines = {{{0, 1}, {2, 1}, {2, 3}, {0, 3}}};
  std::array<cv::Point2d, 4> points;
  for (int k = 0; k < 4; ++k) {
    const std::optional<cv::Point2d> p = intersect(lines[corner_lines[k].first], lines[corner_lines[k].second]);
    if (!p || !finite_inside(*p, cv::Size(sampler.width(), sampler.height())))
      return std::nullopt;
    points[k] = *p;
  }
  return points;
}

std::optional<std::array<cv::Point2d, 4>> LineGridDetector::refined_points(const GreySampler &sampler,
                                                                          const cv::Matx33d &H,
                                                                          StripeReading reading) const
{
  const std::array<cv::Point2d, 4> artwork = marker_.reference_points();
  // The first pass only has to bring the lines within final_edge_search: half the cuts do.
  const std::optional<std::array<cv::Point2d, 4>> first = refinement_pass(
      sampler, H, params_.edge_search, params_.edge_search_width_share, 2.0 * params_.profile_spacing, reading);
  if (!first)
    return std::nullopt;
  const std::optional<std::array<cv::Point2d, 4>> second =
      refinement_pass(sampler, homography(artwork, *first), params_.final_edge_search, 0.0, params_.profile_spacing,
                      reading);
  if (!second)
    return std::nullopt;
  for (int k = 0; k < 4; ++k)
    if (cv::norm((*second)[k] - apply_homography(H, artwork[k])) > params_.max_refinement_shift)
      return std::nullopt;
  return second;
}

std::optional<cv::Matx33d> LineGridDetector::verified_refinement(const GreySampler &sampler,
                                                                  const cv::Matx33d &coarse,
                                                                  StripeReading reading) const
{
  const std::optional<std::array<cv::Point2d, 4>> points = refined_points(sampler, coarse, reading);
  if (!points)
    return std::nullopt;
  const cv::Matx33d H = homography(marker_.reference_points(), *points);
  // The refined lines must still look like the marker (nothing drifted onto a neighbour).
  if (appearance_score(sampler, marker_, H, params_, params_.final_edge_search, reading,
                       tolerates_occluders(reading)) < 0.0)
    return std::nullopt;
  // The robust pass's weaker evidence is held to the model as well: each other stripe refined
  // on its own must lie where the homography of the reference stripes puts it, and no other
  // rotation of the reference rectangle may pass the appearance test (the orientation must be
  // seen: with the orientation line hidden, the half-turned marker looked as good).
  if (reading == StripeReading::ink) {
    if (!other_stripes_agree(sampler, H, reading))
      return std::nullopt;
    for (int rotation = 1; rotation < 4; ++rotation) {
      std::array<cv::Point2d, 4> turned;
      for (int k = 0; k < 4; ++k)
        turned[k] = (*points)[(k + rotation) % 4];
      if (appearance_score(sampler, marker_, homography(marker_.reference_points(), turned), params_,
                           params_.verify_window, reading, tolerates_occluders(reading)) >= 0.0)
        return std::nullopt;
    }
  }
  return H;
}

bool LineGridDetector::tolerates_occluders(StripeReading reading) const
{
  return reading == StripeReading::ink && marker_.stripes.size() > marker_.reference_stripes.size();
}

bool LineGridDetector::other_stripes_agree(const GreySampler &sampler, const cv::Matx33d &H,
                                           StripeReading reading) const
{
  for (int index = 0; index < static_cast<int>(marker_.stripes.size()); ++index) {
    if (std::find(marker_.reference_stripes.begin(), marker_.reference_stripes.end(), index) !=
        marker_.reference_stripes.end())
      continue;
    // Most of it must be seen: with the orientation line hidden, the half-turned hypothesis
    // finds enough of an occluder's edge where it puts that line.
    LineGridParams strict = params_;
    strict.min_profile_fraction = std::max(params_.min_profile_fraction, 1.0 - params_.max_occluded_share);
    const std::optional<ImageLine> line =
        refine_stripe(sampler, marker_, index, H, params_.final_edge_search, params_.profile_spacing, strict, reading);
    if (!line)
      return false;
    const Stripe &stripe = marker_.stripes[index];
    double begin = 0.0, end = 0.0;
    reference_span(marker_, stripe, begin, end);
    for (const double along : {begin, end}) {
      const cv::Point2d p = apply_homography(H, stripe_point(stripe, 0.0, along));
      if (std::abs((*line)[0] * p.x + (*line)[1] * p.y + (*line)[2]) > params_.max_model_residual)
        return false;
    }
  }
  return true;
}

MarkerDetection LineGridDetector::detect(const cv::Mat &image)
{
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3) || image.cols < 2 || image.rows < 2)
    return MarkerDetection::not_found();
  cv::Mat grey = image;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey_, cv::COLOR_BGR2GRAY);
    grey = grey_;
  }
  const GreySampler sampler(grey);
  // The sharp pass first: it is what the real frames' accuracy was measured with, and the
  // robust pass costs more.
  for (const StripeReading reading : {StripeReading::edges, StripeReading::ink})
    for (const cv::Matx33d &coarse : coarse_homographies(grey, sampler, reading))
      if (const std::optional<cv::Matx33d> H = verified_refinement(sampler, coarse, reading))
        return detection_from(*H);
  return MarkerDetection::not_found();
}

MarkerDetection LineGridDetector::detection_from(const cv::Matx33d &H) const
{
  MarkerDetection detection;
  detection.found = true;
  for (const cv::Point2d &p : marker_.reference_points()) {
    const cv::Point2d q = apply_homography(H, p);
    detection.points.emplace_back(q.y, q.x);  // vpImagePoint is (row, column)
  }
  const cv::Point2d c = apply_homography(H, marker_.center());
  detection.center = vpImagePoint(c.y, c.x);
  detection.artwork_to_image = H;
  return detection;
}

}  // namespace vservo
