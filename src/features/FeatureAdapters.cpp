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
  std::vector<vpFeaturePoint> features;
  features.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(camera, points[i], x, y);
    vpFeaturePoint feature;
    feature.buildFrom(x, y, Z[i]);
    features.push_back(feature);
  }
  return features;
}

}  // namespace vservo
