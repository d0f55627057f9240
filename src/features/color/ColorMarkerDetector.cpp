#include <vservo/features/color/ColorMarkerDetector.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/features/color/ColorSegmentation.h>
#include <vservo/features/color/DiscCentre.h>

namespace vservo {
namespace {

// More candidates than this of one colour means a scene full of look-alikes; the search over
// combinations stays small (at most 4 * C(8,3) = 224 quadruples).
constexpr std::size_t kMaxCandidates = 8;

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

bool inside(const cv::Point2d &p, const cv::Size &size)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0 && p.y >= 0 && p.x <= size.width - 1 &&
         p.y <= size.height - 1;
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

MarkerDetection ColorMarkerDetector::detect(const cv::Mat &image)
{
  if (image.type() != CV_8UC3 || image.empty())
    return MarkerDetection::not_found();
  const std::vector<DiscBlob> blobs = find_disc_blobs(image, params_);
  const std::vector<std::size_t> reds = largest_of_color(blobs, DiscColor::red);
  const std::vector<std::size_t> blues = largest_of_color(blobs, DiscColor::blue);

  // Sub-pixel refinement is the expensive step: done at most once per blob.
  std::map<std::size_t, std::optional<DiscBlob>> refined;
  const auto refine = [&](std::size_t k) -> const std::optional<DiscBlob> & {
    auto found = refined.find(k);
    if (found == refined.end())
      found = refined.emplace(k, refine_disc(image, blobs[k], params_)).first;
    return found->second;
  };

  std::optional<color_marker::MarkerFit> best;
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
          }
        }
  if (!best)
    return MarkerDetection::not_found();
  for (const cv::Point2d &p : best->points)
    if (!inside(p, image.size()))
      return MarkerDetection::not_found();

  MarkerDetection detection;
  detection.found = true;
  for (const cv::Point2d &p : best->points)
    detection.points.emplace_back(p.y, p.x);
  detection.center = vpImagePoint(best->centre.y, best->centre.x);
  detection.artwork_to_image = best->artwork_to_image;
  return detection;
}

}  // namespace vservo
