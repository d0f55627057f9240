// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Views of a line-grid marker for its tests: the plate seen through a known homography, rendered
// by exact area sampling of its stripes.

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <vservo/features/linegrid/LineGridMarker.h>

namespace vservo::test {

inline constexpr int kWidth = 640, kHeight = 480;
inline constexpr double kPlateGrey = 215.0, kInkGrey = 30.0, kBackgroundGrey = 95.0;

/// Camera looking at the plate: artwork pixel -> image pixel for a plate of 0.25 m (1 mm per
/// artwork pixel) at `distance` m, turned by `roll` in its plane and tilted by `tilt` about the
/// image's x axis (both degrees).
inline cv::Matx33d plate_homography(double roll, double tilt, double distance = 0.55, cv::Point2d shift = {0.0, 0.0})
{
  const double r = roll * CV_PI / 180.0, t = tilt * CV_PI / 180.0;
  const cv::Matx33d Rz(std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1);
  const cv::Matx33d Rx(1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t));
  const cv::Matx33d R = Rx * Rz;
  const cv::Matx33d K(823.0, 0, kWidth / 2.0 + shift.x, 0, 823.0, kHeight / 2.0 + shift.y, 0, 0, 1);
  const cv::Matx33d plane(R(0, 0), R(0, 1), 0, R(1, 0), R(1, 1), 0, R(2, 0), R(2, 1), distance);
  const cv::Matx33d artwork_to_metres(0.001, 0, -0.125, 0, 0.001, -0.125, 0, 0, 1);
  return K * plane * artwork_to_metres;
}

inline bool on_stripe(const std::vector<Stripe> &stripes, double x, double y)
{
  return std::any_of(stripes.begin(), stripes.end(), [&](const Stripe &s) {
    return std::abs((s.vertical ? x : y) - s.center) <= 0.5 * s.width;
  });
}

/// The plate ([-0.5, 249.5]^2 in artwork pixels) with `stripes`, seen through H: each pixel is
/// the mean of 4 x 4 exact point samples of the artwork, then a slight blur and noise.
inline cv::Mat render(const std::vector<Stripe> &stripes, const cv::Matx33d &H, unsigned seed = 1)
{
  const cv::Matx33d to_artwork = H.inv();
  cv::Mat image(kHeight, kWidth, CV_32F);
  constexpr int kSub = 4;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      double sum = 0.0;
      for (int j = 0; j < kSub; ++j)
        for (int i = 0; i < kSub; ++i) {
          const cv::Vec3d a = to_artwork * cv::Vec3d(x - 0.5 + (i + 0.5) / kSub, y - 0.5 + (j + 0.5) / kSub, 1.0);
          const double u = a[0] / a[2], v = a[1] / a[2];
          const bool plate = a[2] > 0 && u >= -0.5 && u <= 249.5 && v >= -0.5 && v <= 249.5;
          sum += !plate ? kBackgroundGrey : on_stripe(stripes, u, v) ? kInkGrey : kPlateGrey;
        }
      image.at<float>(y, x) = static_cast<float>(sum / (kSub * kSub));
    }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.7);
  cv::Mat noise(image.size(), CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 2.0);
  cv::Mat grey;
  cv::Mat(image + noise).convertTo(grey, CV_8U);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace vservo::test
