#include "features/FeatureAdapters.h"

#include <visp3/core/vpPixelMeterConversion.h>

namespace vservo {

std::vector<vpFeaturePoint> to_feature_points(const MarkerDetection &detection, const vpCameraParameters &camera,
                                              double Z)
{
  std::vector<vpFeaturePoint> features;
  features.reserve(detection.points.size());
  for (const vpImagePoint &p : detection.points) {
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(camera, p, x, y);
    vpFeaturePoint feature;
    feature.buildFrom(x, y, Z);
    features.push_back(feature);
  }
  return features;
}

}  // namespace vservo
