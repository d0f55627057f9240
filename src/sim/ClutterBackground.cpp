// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/ClutterBackground.h>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>

#include <vservo/sim/BackgroundTexture.h>

namespace vservo {
namespace {

cv::Scalar random_colour(cv::RNG &rng)
{
  // One in three saturated (a pure-ish hue), the rest muted greys and pastels.
  if (rng.uniform(0, 3) == 0) {
    cv::Scalar c(rng.uniform(0, 60), rng.uniform(0, 60), rng.uniform(0, 60));
    c[rng.uniform(0, 3)] = rng.uniform(170, 256);
    return c;
  }
  const int base = rng.uniform(30, 230);
  return {double(base + rng.uniform(-25, 26)), double(base + rng.uniform(-25, 26)), double(base + rng.uniform(-25, 26))};
}

void draw_checkerboard(cv::Mat &image, cv::RNG &rng)
{
  const int cell = rng.uniform(6, 20), n = rng.uniform(3, 7);
  const cv::Point origin(rng.uniform(0, image.cols - n * cell), rng.uniform(0, image.rows - n * cell));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      cv::rectangle(image, cv::Rect(origin.x + j * cell, origin.y + i * cell, cell, cell),
                    (i + j) % 2 ? cv::Scalar(20, 20, 20) : cv::Scalar(235, 235, 235), cv::FILLED);
}

}  // namespace

vpImage<vpRGBa> draw_cluttered_background(std::uint64_t seed)
{
  cv::Mat bgr;
  vpImageConvert::convert(draw_default_background(), bgr);
  cv::RNG rng(seed);
  const auto point = [&] { return cv::Point(rng.uniform(0, bgr.cols), rng.uniform(0, bgr.rows)); };
  for (int k = 0; k < 320; ++k) {
    const int thickness = rng.uniform(0, 2) ? cv::FILLED : rng.uniform(1, 6);
    switch (rng.uniform(0, 4)) {
    case 0: {
      const cv::Point a = point();
      const cv::Point b = a + cv::Point(rng.uniform(-120, 121), rng.uniform(-120, 121));
      cv::rectangle(bgr, a, b, random_colour(rng), thickness, cv::LINE_AA);
      break;
    }
    case 1:
      cv::circle(bgr, point(), rng.uniform(4, 45), random_colour(rng), thickness, cv::LINE_AA);
      break;
    case 2: {
      const cv::Point a = point();
      cv::line(bgr, a, a + cv::Point(rng.uniform(-300, 301), rng.uniform(-300, 301)), random_colour(rng),
               rng.uniform(1, 5), cv::LINE_AA);
      break;
    }
    default:
      draw_checkerboard(bgr, rng);
      break;
    }
  }
  vpImage<vpRGBa> image;
  vpImageConvert::convert(bgr, image);
  return image;
}

}  // namespace vservo
