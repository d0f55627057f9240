// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/FeatureAdapters.h>

#include <stdexcept>
#include <string>

#include <visp3/core/vpPixelMeterConversion.h>

namespace vservo {

std::vector<vpFeaturePoint> to_feature_points(const MarkerDetection &detection, const vpCameraParameters &camera,
                                              double Z)
{
  return to_feature_points(detection.points, camera, std::vector<double>(detection.points.size(), Z));
}

std::vector<vpFeaturePoint> to_feature_points(const std::vector<vpImagePoint> &points,
                                              const vpCameraParameters &camera, const std::vector<double> &Z)
{
  if (Z.size() != points.size())
    throw std::invalid_argument("feature points: " + std::to_string(Z.size()) + " depths for " +
                                std::to_string(points.size()) + " points");
  std::vector<cv::Point2d> normalised;
  normalised.reserve(points.size());
  for (const vpImagePoint &p : points) {
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(camera, p, x, y);
    normalised.emplace_back(x, y);
  }
  return to_feature_points(normalised, Z);
}

std::vector<vpFeaturePoint> to_feature_points(const std::vector<cv::Point2d> &normalised, const std::vector<double> &Z)
{
  if (Z.size() != normalised.size())
    throw std::invalid_argument("feature points: " + std::to_string(Z.size()) + " depths for " +
                                std::to_string(normalised.size()) + " points");
  std::vector<vpFeaturePoint> features;
  features.reserve(normalised.size());
  for (std::size_t i = 0; i < normalised.size(); ++i) {
    vpFeaturePoint feature;
    feature.buildFrom(normalised[i].x, normalised[i].y, Z[i]);
    features.push_back(feature);
  }
  return features;
}

}  // namespace vservo
