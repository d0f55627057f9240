// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/synth/SyntheticDegradations.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vservo {
namespace {

void require(bool condition, const std::string &what)
{
  if (!condition)
    throw std::invalid_argument("synthetic conditions: " + what);
}

void validate(const SyntheticConditions &c)
{
  require(std::isfinite(c.gradient) && c.gradient >= 0.0, "gradient must be a finite number >= 0");
  require(std::isfinite(c.gradient_half_length_px) && c.gradient_half_length_px > 0.0,
          "gradient half length must be > 0 px");
  require(std::isfinite(c.motion_blur_px) && c.motion_blur_px >= 0.0 && c.motion_blur_px <= 500.0,
          "motion blur length must be in 0..500 px");
  require(std::isfinite(c.gamma) && c.gamma > 0.0, "gamma must be a finite number > 0");
  require(c.jpeg_quality >= 0 && c.jpeg_quality <= 100, "JPEG quality must be 0 (none) or 1..100");
  require(std::isfinite(c.sensor.illumination_gain) && c.sensor.illumination_gain >= 0.0,
          "gain must be a finite number >= 0");
}

void draw_occluders(cv::Mat &image, const std::vector<Occluder> &occluders)
{
  constexpr int shift = 4;  // sub-pixel polygon corners, 1/16 px
  for (const Occluder &o : occluders) {
    std::vector<cv::Point> corners;
    for (const cv::Point2d &p : o.polygon)
      corners.emplace_back(cvRound(p.x * (1 << shift)), cvRound(p.y * (1 << shift)));
    if (corners.size() >= 3)
      cv::fillPoly(image, std::vector<std::vector<cv::Point>>{corners}, o.bgr, cv::LINE_AA, shift);
  }
}

// Gain times the linear gradient, as one multiplicative light field (one saturation).
void illuminate(cv::Mat &image, const SyntheticConditions &c)
{
  const double gain = c.sensor.illumination_gain;
  if (c.gradient == 0.0) {
    if (gain != 1.0)
      image.convertTo(image, -1, gain, 0.0);
    return;
  }
  const double dx = std::cos(c.gradient_angle_rad) / c.gradient_half_length_px;
  const double dy = std::sin(c.gradient_angle_rad) / c.gradient_half_length_px;
  cv::Mat field(image.size(), CV_32F);
  for (int y = 0; y < field.rows; ++y) {
    float *row = field.ptr<float>(y);
    for (int x = 0; x < field.cols; ++x) {
      const double s = (x - c.gradient_origin.x) * dx + (y - c.gradient_origin.y) * dy;
      row[x] = static_cast<float>(std::max(0.0, gain * (1.0 + c.gradient * s)));
    }
  }
  cv::Mat lit;
  image.convertTo(lit, CV_32FC3);
  cv::Mat field3;
  cv::merge(std::vector<cv::Mat>{field, field, field}, field3);
  cv::multiply(lit, field3, lit);
  lit.convertTo(image, CV_8UC3);  // saturate_cast clips to 0..255
}

void apply_gamma(cv::Mat &image, double gamma)
{
  cv::Mat lut(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i)
    lut.at<uchar>(i) = cv::saturate_cast<uchar>(255.0 * std::pow(i / 255.0, gamma));
  cv::LUT(image, lut, image);
}

void jpeg_round_trip(cv::Mat &image, int quality)
{
  std::vector<uchar> bytes;
  if (!cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw std::runtime_error("JPEG encoding failed");
  image = cv::imdecode(bytes, cv::IMREAD_COLOR);
}

}  // namespace

cv::Mat motion_blur_kernel(double length_px, double angle_rad)
{
  require(std::isfinite(length_px) && length_px >= 0.0, "motion blur length must be >= 0");
  const int half = static_cast<int>(std::ceil(length_px / 2.0)) + 1;
  cv::Mat kernel = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
  // Samples every 1/8 px along the path, each splatted bilinearly: the kernel's centroid is
  // its centre for any length and angle.
  const int steps = std::max(1, static_cast<int>(std::ceil(length_px * 8.0)));
  for (int k = 0; k <= steps; ++k) {
    const double t = length_px * (static_cast<double>(k) / steps - 0.5);
    const double x = half + t * std::cos(angle_rad), y = half + t * std::sin(angle_rad);
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    kernel.at<float>(y0, x0) += static_cast<float>((1 - fx) * (1 - fy));
    kernel.at<float>(y0, x0 + 1) += static_cast<float>(fx * (1 - fy));
    kernel.at<float>(y0 + 1, x0) += static_cast<float>((1 - fx) * fy);
    kernel.at<float>(y0 + 1, x0 + 1) += static_cast<float>(fx * fy);
  }
  return kernel / cv::sum(kernel)[0];
}

void apply_synthetic_conditions(cv::Mat &image, const SyntheticConditions &conditions, std::uint64_t frame_index)
{
  validate(conditions);
  if (image.type() != CV_8UC3)
    throw std::invalid_argument("synthetic conditions: expected an 8-bit BGR image");
  draw_occluders(image, conditions.occluders);
  illuminate(image, conditions);
  if (conditions.motion_blur_px > 0.0)
    cv::filter2D(image, image, -1, motion_blur_kernel(conditions.motion_blur_px, conditions.motion_blur_angle_rad),
                 cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT101);
  ImageDegradation optics_and_sensor = conditions.sensor;
  optics_and_sensor.illumination_gain = 1.0;  // applied above, together with the gradient
  degrade_image(image, optics_and_sensor, frame_index);
  if (conditions.gamma != 1.0)
    apply_gamma(image, conditions.gamma);
  if (conditions.jpeg_quality > 0)
    jpeg_round_trip(image, conditions.jpeg_quality);
}

}  // namespace vservo
