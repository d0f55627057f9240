// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Conversions of detected points to the types ViSP's servoing works with.

#include <vector>

#include <opencv2/core.hpp>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/visual_features/vpFeaturePoint.h>

#include <vservo/features/MarkerDetection.h>

namespace vservo {

/// Each reference point as a vpFeaturePoint in normalised coordinates, with depth `Z`.
std::vector<vpFeaturePoint> to_feature_points(const MarkerDetection &detection, const vpCameraParameters &camera,
                                              double Z);

/// Pixels as vpFeaturePoints (normalised coordinates), point i with depth `Z[i]` (metres).
std::vector<vpFeaturePoint> to_feature_points(const std::vector<vpImagePoint> &points,
                                              const vpCameraParameters &camera, const std::vector<double> &Z);

/// Normalised image coordinates (x, y) as vpFeaturePoints, point i with depth `Z[i]` (metres).
std::vector<vpFeaturePoint> to_feature_points(const std::vector<cv::Point2d> &normalised, const std::vector<double> &Z);

}  // namespace vservo
