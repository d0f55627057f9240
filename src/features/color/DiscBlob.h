// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A disc seen in the image: its colour and the moments of its region.

#include <vector>

#include <opencv2/core.hpp>

namespace vservo {

enum class DiscColor : unsigned char { red, blue };

struct DiscBlob {
  DiscColor color = DiscColor::blue;
  /// Full-resolution pixels.
  double area = 0.0;
  cv::Point2d centre;
  /// Second central moments. A filled ellipse's boundary lies at Mahalanobis distance 2.
  cv::Matx22d covariance;
};

/// `count` points evenly spaced in angle on the blob's moment ellipse scaled by `scale`
/// (1 = the boundary of the filled ellipse).
std::vector<cv::Point2d> ellipse_ring(const DiscBlob &blob, double scale, int count);

/// Minor / major axis length of the moment ellipse (1 for a circle).
double axis_ratio(const cv::Matx22d &covariance);

/// Half the minor axis of the filled ellipse with these moments, in pixels.
double minor_radius(const cv::Matx22d &covariance);

}  // namespace vservo
