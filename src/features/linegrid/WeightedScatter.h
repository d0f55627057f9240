// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Weighted first and second moments of 2-D points: the least-squares line through them is
// their weighted mean along the scatter's principal axis.

#include <cmath>

#include <opencv2/core.hpp>

namespace vservo {

class WeightedScatter {
public:
  void add(double x, double y, double w)
  {
    sw_ += w;
    sx_ += w * x;
    sy_ += w * y;
    sxx_ += w * x * x;
    sxy_ += w * x * y;
    syy_ += w * y * y;
  }

  /// True when no point with positive weight was added.
  bool empty() const { return sw_ <= 0.0; }

  /// The weighted mean; empty() must be false.
  cv::Point2d mean() const { return cv::Point2d(sx_ / sw_, sy_ / sw_); }

  /// Unit vector along the principal axis (its sign is arbitrary); empty() must be false.
  cv::Point2d axis() const
  {
    const cv::Point2d m = mean();
    const double cxx = sxx_ / sw_ - m.x * m.x, cxy = sxy_ / sw_ - m.x * m.y, cyy = syy_ / sw_ - m.y * m.y;
    const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
    return cv::Point2d(std::cos(angle), std::sin(angle));
  }

private:
  double sw_ = 0.0, sx_ = 0.0, sy_ = 0.0, sxx_ = 0.0, sxy_ = 0.0, syy_ = 0.0;
};

}  // namespace vservo
