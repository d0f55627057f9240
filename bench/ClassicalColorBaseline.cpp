// SPDX-License-Identifier: GPL-2.0-or-later
#include "ClassicalColorBaseline.h"

#include <algorithm>
#include <array>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <vservo/features/color/ColorMarkerLayout.h>

namespace vservo::bench {
namespace {

struct Blob {
  double area;
  cv::Point2d centre;
};

std::vector<Blob> blobs_of(const cv::Mat &mask, const cv::Mat &kernel)
{
  cv::Mat cleaned;
  cv::morphologyEx(mask, cleaned, cv::MORPH_CLOSE, kernel);
  cv::morphologyEx(cleaned, cleaned, cv::MORPH_OPEN, kernel);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(cleaned, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<Blob> blobs;
  for (const auto &contour : contours) {
    const cv::Moments m = cv::moments(contour);
    if (m.m00 >= 150.0)
      blobs.push_back({m.m00, cv::Point2d(m.m10 / m.m00, m.m01 / m.m00)});
  }
  std::sort(blobs.begin(), blobs.end(), [](const Blob &a, const Blob &b) { return a.area > b.area; });
  return blobs;
}

}  // namespace

MarkerDetection classical_color_detect(const cv::Mat &bgr)
{
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::Mat red_low, red_high, red, blue;
  cv::inRange(hsv, cv::Scalar(0, 100, 60), cv::Scalar(10, 255, 255), red_low);
  cv::inRange(hsv, cv::Scalar(170, 100, 60), cv::Scalar(180, 255, 255), red_high);
  cv::bitwise_or(red_low, red_high, red);
  cv::inRange(hsv, cv::Scalar(100, 80, 30), cv::Scalar(135, 255, 255), blue);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  const std::vector<Blob> reds = blobs_of(red, kernel);
  const std::vector<Blob> blues = blobs_of(blue, kernel);
  if (reds.empty() || blues.size() < 3)
    return MarkerDetection::not_found();
  const std::array<cv::Point2d, 4> centres{reds[0].centre, blues[0].centre, blues[1].centre, blues[2].centre};
  const auto order = color_marker::clockwise_order(centres, 0);
  if (!order)
    return MarkerDetection::not_found();
  MarkerDetection detection;
  detection.found = true;
  cv::Point2d mean(0, 0);
  for (const int k : *order) {
    detection.points.emplace_back(centres[k].y, centres[k].x);
    mean += 0.25 * centres[k];
  }
  detection.center = vpImagePoint(mean.y, mean.x);
  return detection;
}

}  // namespace vservo::bench
