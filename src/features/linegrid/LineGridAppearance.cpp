#include <vservo/features/linegrid/LineGridAppearance.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <vservo/core/Statistics.h>
#include <vservo/features/linegrid/LineGridGeometry.h>

namespace vservo {
namespace {

constexpr int kPlacesPerStripe = 10;
// White plate is read this far (image px) beyond the stripe's edge plus the window.
constexpr double kPlateGap = 2.0;
constexpr double kProfileStep = 0.5;

struct StripeLevels {
  double contrast = -1.0;
  std::vector<double> dark, plate;
};

StripeLevels stripe_levels(const GreySampler &image, const LineGridMarker &marker, const Stripe &stripe,
                           const cv::Matx33d &H, double window)
{
  double begin = 0.0, end = 0.0;
  reference_span(marker, stripe, begin, end);
  StripeLevels levels;
  std::vector<double> contrasts;
  int places = 0;
  for (int k = 0; k < kPlacesPerStripe; ++k) {
    const double along = begin + (k + 0.5) * (end - begin) / kPlacesPerStripe;
    const double scale = local_scale(H, stripe_point(stripe, 0.0, along));
    if (scale <= 0.0)
      return levels;
    const double reach = (window + kPlateGap + 2.0) / scale;
    if (near_crossing(marker, stripe, along, reach))
      continue;
    ++places;
    const StripeSection s = stripe_section(H, stripe, along);
    const cv::Point2d left_plate = s.center + (s.left - window - kPlateGap) * s.normal;
    const cv::Point2d right_plate = s.center + (s.right + window + kPlateGap) * s.normal;
    if (!image.inside(left_plate) || !image.inside(right_plate))
      continue;
    double dark = 255.0;
    // A thin stripe lies somewhere in the window around its predicted centre; a wide one
    // covers the window, so the window's darkest grey is the stripe's either way.
    const double dark_reach = window + std::min(0.5 * (s.right - s.left), 1.0);
    for (double u = -dark_reach; u <= dark_reach; u += kProfileStep)
      dark = std::min(dark, image.at(s.center + u * s.normal));
    const double plate = std::min(image.at(left_plate), image.at(right_plate));
    contrasts.push_back((plate - dark) / std::max(plate, 1.0));
    levels.dark.push_back(dark);
    levels.plate.push_back(plate);
  }
  // Most places must be readable: a marker half outside the image is not a detection.
  if (places == 0 || contrasts.size() * 10 < static_cast<std::size_t>(places) * 8)
    return levels;
  levels.contrast = median(contrasts);
  return levels;
}

// The longest run (image px) of samples darker than `threshold` on the artwork segment a -> b,
// skipping samples within `clearance` (artwork px) of the marker's stripes parallel to `skip`.
double longest_dark_run(const GreySampler &image, const LineGridMarker &marker, const cv::Matx33d &H,
                        const cv::Point2d &a, const cv::Point2d &b, bool skip_vertical, double clearance,
                        double threshold)
{
  const double length = cv::norm(apply_homography(H, b) - apply_homography(H, a));
  const int samples = std::max(2, static_cast<int>(length / kProfileStep));
  const double step_px = length / samples;
  double longest = 0.0, run = 0.0;
  for (int k = 0; k <= samples; ++k) {
    const cv::Point2d p = a + (b - a) * (static_cast<double>(k) / samples);
    const double coordinate = skip_vertical ? p.x : p.y;
    const bool on_stripe = std::any_of(marker.stripes.begin(), marker.stripes.end(), [&](const Stripe &s) {
      return s.vertical == skip_vertical && std::abs(coordinate - s.center) < 0.5 * s.width + clearance;
    });
    const cv::Point2d q = apply_homography(H, p);
    if (on_stripe || !image.inside(q) || image.at(q) >= threshold) {
      run = 0.0;
      continue;
    }
    run += step_px;
    longest = std::max(longest, run);
  }
  return longest;
}

}  // namespace

double appearance_score(const GreySampler &image, const LineGridMarker &marker, const cv::Matx33d &artwork_to_image,
                        const LineGridParams &params, double window)
{
  double score = 1.0;
  std::vector<double> dark, plate;
  for (const Stripe &stripe : marker.stripes) {
    const StripeLevels levels = stripe_levels(image, marker, stripe, artwork_to_image, window);
    if (levels.contrast < params.min_stripe_contrast)
      return -1.0;
    score = std::min(score, levels.contrast);
    dark.insert(dark.end(), levels.dark.begin(), levels.dark.end());
    plate.insert(plate.end(), levels.plate.begin(), levels.plate.end());
  }

  // Probes across the inside of the reference rectangle at a quarter, half and three quarters
  // of its height (crossing the vertical stripes) and of its width (crossing the horizontal ones).
  const double threshold = 0.5 * (median(dark) + median(plate));
  const std::array<cv::Point2d, 4> corners = marker.reference_points();
  const double scale = local_scale(artwork_to_image, marker.center());
  const double clearance = (window + 1.0) / std::max(scale, 1e-6);
  for (const double f : {0.25, 0.5, 0.75}) {
    const double y = corners[0].y + f * (corners[3].y - corners[0].y);
    const double x = corners[0].x + f * (corners[1].x - corners[0].x);
    if (longest_dark_run(image, marker, artwork_to_image, {corners[0].x, y}, {corners[1].x, y}, true, clearance,
                         threshold) > params.max_unexpected_dark_run ||
        longest_dark_run(image, marker, artwork_to_image, {x, corners[0].y}, {x, corners[3].y}, false, clearance,
                         threshold) > params.max_unexpected_dark_run)
      return -1.0;
  }
  return score;
}

}  // namespace vservo
