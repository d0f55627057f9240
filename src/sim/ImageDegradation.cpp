// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/ImageDegradation.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace vservo {
namespace {

void require_non_negative(double value, const char *what)
{
  if (!std::isfinite(value) || value < 0.0)
    throw std::invalid_argument(std::string("image degradation: ") + what +
                                " must be a finite number >= 0, got " + std::to_string(value));
}

}  // namespace

void degrade_image(cv::Mat &image, const ImageDegradation &degradation, std::uint64_t frame_index)
{
  require_non_negative(degradation.illumination_gain, "illumination gain");
  require_non_negative(degradation.blur_sigma_px, "blur sigma");
  require_non_negative(degradation.noise_sigma, "noise sigma");
  if (degradation.illumination_gain != 1.0)
    image.convertTo(image, -1, degradation.illumination_gain, 0.0);
  if (degradation.blur_sigma_px > 0.0)
    cv::GaussianBlur(image, image, cv::Size(0, 0), degradation.blur_sigma_px);
  if (degradation.noise_sigma > 0.0) {
    cv::Mat noise(image.size(), CV_MAKETYPE(CV_32F, image.channels()));
    cv::RNG rng(degradation.noise_seed + frame_index);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, degradation.noise_sigma);
    cv::Mat noisy;
    image.convertTo(noisy, noise.type());
    noisy += noise;
    noisy.convertTo(image, image.type());  // saturate_cast clips to 0..255
  }
}

}  // namespace vservo
