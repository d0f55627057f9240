// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/StripeInk.h>

#include <algorithm>
#include <cmath>

namespace vservo {
namespace {

constexpr double kStep = 0.5;       // sampling step across the cut, image px
constexpr double kPlateBand = 2.0;  // the plate is the mean of this band beyond the reach, image px
// The plate on either side may differ by this fraction of the brighter side (an illumination
// gradient); more is the border between two objects, not a line on a plate.
constexpr double kMaxSideImbalance = 0.25;

}  // namespace

std::optional<StripeInk> cut_ink(const GreySampler &image, const StripeSection &s, double around, double reach,
                                 std::vector<double> &scratch)
{
  const int half = static_cast<int>(std::ceil((reach + kPlateBand) / kStep));
  const int inner = static_cast<int>(std::floor(reach / kStep));
  scratch.resize(2 * half + 1);
  for (int k = -half; k <= half; ++k) {
    const cv::Point2d p = s.center + (around + k * kStep) * s.normal;
    if (!image.inside(p))
      return std::nullopt;
    scratch[k + half] = image.at(p);
  }
  double left = 0.0, right = 0.0;
  int band = 0;
  for (int k = inner + 1; k <= half; ++k, ++band) {
    left += scratch[half - k];
    right += scratch[half + k];
  }
  if (band == 0)
    return std::nullopt;
  left /= band;
  right /= band;
  if (std::min(left, right) < (1.0 - kMaxSideImbalance) * std::max(left, right))
    return std::nullopt;
  const double middle = 0.5 * (inner + 1 + half) * kStep;  // where the two plate levels are read
  StripeInk ink;
  double moment = 0.0, mass = 0.0;
  for (int k = -inner; k <= inner; ++k) {
    const double u = k * kStep;
    const double plate = 0.5 * (left + right) + 0.5 * (right - left) * u / middle;
    if (plate < 1.0)
      return std::nullopt;
    const double darkness = (plate - scratch[k + half]) / plate;
    ink.ink_width += darkness * kStep;
    ink.peak = std::max(ink.peak, darkness);
    // Negative darkness (noise, a brighter spot) would pull the centroid anywhere.
    const double weight = std::max(darkness, 0.0);
    moment += weight * u;
    mass += weight;
  }
  if (mass <= 0.0 || ink.ink_width <= 0.0)
    return std::nullopt;
  ink.centroid = around + moment / mass;
  ink.plate = 0.5 * (left + right) + 0.5 * (right - left) * (moment / mass) / middle;
  return ink;
}

std::optional<StripeInk> centred_ink(const GreySampler &image, const StripeSection &s, double around, double reach,
                                     int rounds, std::vector<double> &scratch)
{
  std::optional<StripeInk> ink = cut_ink(image, s, around, reach, scratch);
  for (int round = 1; ink && round < rounds; ++round) {
    const double shift = ink->centroid - around;
    around = ink->centroid;
    if (std::abs(shift) < 0.02)
      break;
    ink = cut_ink(image, s, around, reach, scratch);
  }
  return ink;
}

}  // namespace vservo
