// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/BackgroundTexture.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>

#include <vservo/io/ImageFile.h>

namespace vservo {
namespace {

// Zero-mean noise smoothed to blobs of about `scale` pixels, normalised to unit deviation.
cv::Mat smooth_noise(cv::RNG &rng, const cv::Size &size, double scale)
{
  cv::Mat noise(size, CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), scale);
  cv::Scalar mean, deviation;
  cv::meanStdDev(noise, mean, deviation);
  return (noise - mean[0]) / deviation[0];
}

}  // namespace

vpImage<vpRGBa> draw_default_background()
{
  const cv::Size size(1280, 1024);
  cv::RNG rng(20261213);
  const cv::Mat light = 0.5 * smooth_noise(rng, size, 4) + 0.8 * smooth_noise(rng, size, 16) +
                        smooth_noise(rng, size, 64);
  const cv::Mat tint = smooth_noise(rng, size, 96);
  cv::Mat bgr(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double l = 140.0 + 28.0 * light.at<float>(y, x);
      const double t = 5.0 * tint.at<float>(y, x);
      // Kept within 25..235: never black (the renderer's "nothing here") nor saturated.
      const auto level = [](double value) { return static_cast<uchar>(std::clamp(value, 25.0, 235.0)); };
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(level(l - t), level(l), level(l + t));
    }
  }
  vpImage<vpRGBa> image;
  vpImageConvert::convert(bgr, image);
  return image;
}

vpImage<vpRGBa> load_background(const std::string &path)
{
  if (path.empty())
    return draw_default_background();
  return read_colour_image(path, "background image");
}

}  // namespace vservo
