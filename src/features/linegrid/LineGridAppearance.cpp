// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/LineGridAppearance.h>

#include <algorithm>
#include <cmath>
#include <optional>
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
  double spread = 0.0;  ///< image px, the median blurred width (ink reading only)
};

// Most places must be readable: a marker half outside the image is not a detection.
bool enough_places(std::size_t read, int places) { return places > 0 && read * 10 >= static_cast<std::size_t>(places) * 8; }

// One place of a stripe's ink reading.
struct InkPlace {
  cv::Point2d at;  ///< image point
  double fraction = 0.0;  ///< ink width over the predicted width
  double spread = 0.0;
  double plate = 0.0;
  double dark = 0.0;
};

// The ink reading of a stripe: at each place, its ink within the blur's reach (never more than
// halfway to the next parallel stripe) against its predicted width. `places` counts the places
// away from crossings, read or not.
std::vector<InkPlace> ink_places(const GreySampler &image, const LineGridMarker &marker, const Stripe &stripe,
                                 const cv::Matx33d &H, double window, const LineGridParams &params, int &places)
{
  double begin = 0.0, end = 0.0;
  reference_span(marker, stripe, begin, end);
  std::vector<InkPlace> read;
  std::vector<double> scratch;
  const double gap = half_gap(marker, stripe);
  places = 0;
  for (int k = 0; k < kPlacesPerStripe; ++k) {
    const double along = begin + (k + 0.5) * (end - begin) / kPlacesPerStripe;
    const double scale = local_scale(H, stripe_point(stripe, 0.0, along));
    if (scale <= 0.0)
      return {};
    const StripeSection s = stripe_section(H, stripe, along);
    const double width = s.right - s.left;
    const double reach = std::min(0.5 * width + window + params.max_blur_px, std::max(0.5 * width + 1.0, gap * scale));
    if (near_crossing(marker, stripe, along, (reach + kPlateGap) / scale))
      continue;
    ++places;
    const std::optional<StripeInk> ink = cut_ink(image, s, 0.5 * (s.left + s.right), reach, scratch);
    if (ink)
      read.push_back({s.center, ink->ink_width / std::max(width, 1e-6), ink->spread(), ink->plate,
                      ink->plate * (1.0 - ink->peak)});
  }
  return read;
}

// The plate's grey as a plane over the image (illumination gain and gradient), fitted to the
// places' plate levels, refitted once without the places more than kPlateTolerance off it (an
// occluder's grey). Empty when fewer than three places fit.
constexpr double kPlateTolerance = 0.2;
std::optional<cv::Vec3d> plate_plane(const std::vector<InkPlace> &places)
{
  std::optional<cv::Vec3d> plane;
  for (int round = 0; round < 2; ++round) {
    cv::Mat A(0, 3, CV_64F), y(0, 1, CV_64F);
    for (const InkPlace &p : places) {
      if (plane && std::abs(p.plate - plane->dot({1.0, p.at.x, p.at.y})) > kPlateTolerance * p.plate)
        continue;
      A.push_back(cv::Mat(cv::Matx13d(1.0, p.at.x, p.at.y)));
      y.push_back(p.plate);
    }
    cv::Vec3d solution;
    if (A.rows < 3 || !cv::solve(A, y, solution, cv::DECOMP_SVD))
      return plane;
    plane = solution;
  }
  return plane;
}

// A stripe's levels from the places whose plate is the plate (an occluder over the stripe reads
// as a cut with another grey), or contrast -1 when too few are left or the ink is too much.
StripeLevels ink_levels(const std::vector<InkPlace> &read, int places, const cv::Vec3d &plane, double hidden_share,
                        const LineGridParams &params)
{
  StripeLevels levels;
  std::vector<double> fractions, spreads;
  for (const InkPlace &p : read) {
    const double expected = plane.dot({1.0, p.at.x, p.at.y});
    if (std::abs(p.plate - expected) > kPlateTolerance * std::max(expected, 1.0))
      continue;
    fractions.push_back(p.fraction);
    spreads.push_back(p.spread);
    levels.dark.push_back(p.dark);
    levels.plate.push_back(p.plate);
  }
  if (places == 0 || static_cast<double>(fractions.size()) < (1.0 - hidden_share) * places)
    return levels;
  const double fraction = median(fractions);
  if (fraction > params.max_ink_fraction)
    return levels;
  levels.contrast = fraction;
  levels.spread = median(spreads);
  return levels;
}

// Every stripe's ink levels, in the order of marker.stripes, and the plate plane; empty when the
// plate cannot be fitted.
std::vector<StripeLevels> all_ink_levels(const GreySampler &image, const LineGridMarker &marker, const cv::Matx33d &H,
                                         double window, double hidden_share, const LineGridParams &params,
                                         cv::Vec3d &plate_grey)
{
  std::vector<std::vector<InkPlace>> read;
  std::vector<int> places;
  std::vector<InkPlace> all;
  for (const Stripe &stripe : marker.stripes) {
    places.push_back(0);
    read.push_back(ink_places(image, marker, stripe, H, window, params, places.back()));
    all.insert(all.end(), read.back().begin(), read.back().end());
  }
  const std::optional<cv::Vec3d> plane = plate_plane(all);
  if (!plane)
    return {};
  std::vector<StripeLevels> levels;
  for (std::size_t k = 0; k < read.size(); ++k)
    levels.push_back(ink_levels(read[k], places[k], *plane, hidden_share, params));
  plate_grey = *plane;
  return levels;
}

// The plate's margins: on each of the four sides, between the outermost stripe and the plate's
// border (the artwork's edge, half a pixel beyond its last pixels), kPlacesPerStripe points along
// the reference span must mostly show the plate's grey. A hypothesis that put a reference line on
// a plate edge or on the wrong line would have background or a stripe there.
bool margins_are_plate(const GreySampler &image, const LineGridMarker &marker, const cv::Matx33d &H,
                       const cv::Vec3d &plate_grey, double hidden_share)
{
  constexpr double kPlateBorder = -0.5, kPlateSize = 250.0;
  for (const bool vertical : {true, false})
    for (const bool low_side : {true, false}) {
      double outer = low_side ? INFINITY : -INFINITY;
      for (const Stripe &s : marker.stripes)
        if (s.vertical == vertical)
          outer = low_side ? std::min(outer, s.center - 0.5 * s.width) : std::max(outer, s.center + 0.5 * s.width);
      const double margin = 0.5 * (outer + (low_side ? kPlateBorder : kPlateBorder + kPlateSize));
      const Stripe line{vertical, margin, 0.0};
      double begin = 0.0, end = 0.0;
      reference_span(marker, line, begin, end);
      int plate = 0, read = 0;
      for (int k = 0; k < kPlacesPerStripe; ++k) {
        const cv::Point2d q = apply_homography(H, stripe_point(line, 0.0, begin + (k + 0.5) * (end - begin) / kPlacesPerStripe));
        if (!image.inside(q))
          continue;
        ++read;
        const double expected = plate_grey.dot({1.0, q.x, q.y});
        plate += std::abs(image.at(q) - expected) <= kPlateTolerance * std::max(expected, 1.0) ? 1 : 0;
      }
      if (read == 0 || plate < (1.0 - hidden_share) * read)
        return false;
    }
  return true;
}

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
  if (!enough_places(contrasts.size(), places))
    return levels;
  levels.contrast = median(contrasts);
  return levels;
}

// The mean grey of five samples over `length` image px along `direction` centred on p (p alone
// when length is 0); samples outside the image are left out.
double smoothed_at(const GreySampler &image, const cv::Point2d &p, const cv::Point2d &direction, double length)
{
  if (length <= 0.0)
    return image.at(p);
  double sum = 0.0;
  int count = 0;
  for (int k = -2; k <= 2; ++k) {
    const cv::Point2d q = p + (0.25 * k * length) * direction;
    if (image.inside(q)) {
      sum += image.at(q);
      ++count;
    }
  }
  return sum / count;  // count >= 1: p itself is inside
}

// What counts as an unexpected dark run on a probe.
struct DarkTest {
  double threshold = 0.0;  ///< grey level (sharp reading)
  /// Ink reading: a sample is dark when darker by this fraction than both samples `side` px
  /// before and after it (a line on the plate, not the inside of an occluder or a gradient);
  /// each sample the mean of five over `smoothing` px.
  double relative_depth = 0.0;
  double side = 0.0;
  double smoothing = 0.0;
};

// The longest run (image px) of dark samples (`test`) on the artwork segment a -> b, skipping
// samples within `clearance` (artwork px) of the marker's stripes parallel to `skip`.
double longest_dark_run(const GreySampler &image, const LineGridMarker &marker, const cv::Matx33d &H,
                        const cv::Point2d &a, const cv::Point2d &b, bool skip_vertical, double clearance,
                        const DarkTest &test)
{
  const double length = cv::norm(apply_homography(H, b) - apply_homography(H, a));
  const cv::Point2d along = (apply_homography(H, b) - apply_homography(H, a)) / std::max(length, 1e-9);
  const int samples = std::max(2, static_cast<int>(length / kProfileStep));
  const double step_px = length / samples;
  // -1: skipped (on a stripe or outside the image).
  std::vector<double> grey(samples + 1, -1.0);
  for (int k = 0; k <= samples; ++k) {
    const cv::Point2d p = a + (b - a) * (static_cast<double>(k) / samples);
    const double coordinate = skip_vertical ? p.x : p.y;
    const bool on_stripe = std::any_of(marker.stripes.begin(), marker.stripes.end(), [&](const Stripe &s) {
      return s.vertical == skip_vertical && std::abs(coordinate - s.center) < 0.5 * s.width + clearance;
    });
    const cv::Point2d q = apply_homography(H, p);
    if (!on_stripe && image.inside(q))
      grey[k] = smoothed_at(image, q, along, test.smoothing);
  }
  const int side = std::max(1, static_cast<int>(std::lround(test.side / step_px)));
  const auto dark = [&](int k) {
    if (grey[k] < 0.0)
      return false;
    if (test.relative_depth <= 0.0)
      return grey[k] < test.threshold;
    if (k < side || k + side > samples || grey[k - side] < 0.0 || grey[k + side] < 0.0)
      return false;
    return grey[k] < (1.0 - test.relative_depth) * std::min(grey[k - side], grey[k + side]);
  };
  double longest = 0.0, run = 0.0;
  for (int k = 0; k <= samples; ++k) {
    run = dark(k) ? run + step_px : 0.0;
    longest = std::max(longest, run);
  }
  return longest;
}

}  // namespace

double appearance_score(const GreySampler &image, const LineGridMarker &marker, const cv::Matx33d &artwork_to_image,
                        const LineGridParams &params, double window, StripeReading reading, bool occluders)
{
  double score = INFINITY;
  std::array<double, 2> spread = {0.0, 0.0};  // the largest blurred spread: horizontal, vertical stripes
  std::vector<double> dark, plate;
  const bool ink = reading == StripeReading::ink;
  // Without occluders a fifth of the places may still be unreadable, as in stripe_levels.
  const double hidden_share = occluders ? params.max_occluded_share : 0.2;
  cv::Vec3d plate_grey;
  const std::vector<StripeLevels> inks =
      ink ? all_ink_levels(image, marker, artwork_to_image, window, hidden_share, params, plate_grey)
          : std::vector<StripeLevels>{};
  if (ink && (inks.empty() || !margins_are_plate(image, marker, artwork_to_image, plate_grey, hidden_share)))
    return -1.0;
  for (std::size_t k = 0; k < marker.stripes.size(); ++k) {
    const Stripe &stripe = marker.stripes[k];
    const StripeLevels levels = ink ? inks[k] : stripe_levels(image, marker, stripe, artwork_to_image, window);
    if (levels.contrast < (ink ? params.min_ink_fraction : params.min_stripe_contrast))
      return -1.0;
    score = std::min(score, levels.contrast);
    spread[stripe.vertical] = std::max(spread[stripe.vertical], levels.spread);
    dark.insert(dark.end(), levels.dark.begin(), levels.dark.end());
    plate.insert(plate.end(), levels.plate.begin(), levels.plate.end());
  }

  // Probes across the inside of the reference rectangle at a quarter, half and three quarters
  // of its height (crossing the vertical stripes) and of its width (crossing the horizontal ones).
  const std::array<cv::Point2d, 4> corners = marker.reference_points();
  const double scale = std::max(local_scale(artwork_to_image, marker.center()), 1e-6);
  DarkTest test;
  test.threshold = 0.5 * (median(dark) + median(plate));
  if (ink)
    test.relative_depth = 0.5 * (1.0 - median(dark) / std::max(median(plate), 1.0));
  // Each probe keeps clear of the stripes it crosses by the window and, blurred, about three
  // quarters of their spread; an extra line would be as blurred as they are.
  const auto run_limit = [&](bool vertical) {
    return ink ? std::max(params.max_unexpected_dark_run, 0.5 * spread[vertical]) : params.max_unexpected_dark_run;
  };
  // With occluders, an occluder's corner may clip one probe, so an extra line must show on two
  // of a family's three.
  const auto probe = [&](const cv::Point2d &a, const cv::Point2d &b, bool vertical) {
    DarkTest t = test;
    if (ink) {
      t.smoothing = 0.5 * spread[vertical];
      t.side = 0.5 * spread[vertical] + 2.0;
    }
    const double clearance = (window + 1.0 + 0.75 * spread[vertical]) / scale;
    return longest_dark_run(image, marker, artwork_to_image, a, b, vertical, clearance, t) <= run_limit(vertical);
  };
  const int max_lined_probes = occluders ? 1 : 0;
  int lined_rows = 0, lined_columns = 0;
  for (const double f : {0.25, 0.5, 0.75}) {
    const double y = corners[0].y + f * (corners[3].y - corners[0].y);
    const double x = corners[0].x + f * (corners[1].x - corners[0].x);
    lined_rows += probe({corners[0].x, y}, {corners[1].x, y}, true) ? 0 : 1;
    lined_columns += probe({x, corners[0].y}, {x, corners[3].y}, false) ? 0 : 1;
    if (lined_rows > max_lined_probes || lined_columns > max_lined_probes)
      return -1.0;
  }
  return score;
}

}  // namespace vservo
