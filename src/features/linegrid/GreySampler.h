// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Bilinear grey-level samples of an 8-bit grey image at sub-pixel positions.

#include <algorithm>

#include <opencv2/core.hpp>

namespace vservo {

class GreySampler {
public:
  /// `grey` is CV_8UC1, at least 2 x 2; the sampler shares its pixels.
  explicit GreySampler(const cv::Mat &grey) : image_(grey)
  {
    CV_Assert(grey.type() == CV_8UC1 && grey.cols >= 2 && grey.rows >= 2);
  }

  int width() const { return image_.cols; }
  int height() const { return image_.rows; }

  /// True when the bilinear neighbourhood of p lies inside the image.
  bool inside(const cv::Point2d &p) const
  {
    return p.x >= 0.0 && p.y >= 0.0 && p.x <= image_.cols - 1.0 && p.y <= image_.rows - 1.0;
  }

  /// The grey level at p, which must be inside().
  double at(const cv::Point2d &p) const
  {
    const int x0 = std::min(static_cast<int>(p.x), image_.cols - 2);
    const int y0 = std::min(static_cast<int>(p.y), image_.rows - 2);
    const double fx = p.x - x0, fy = p.y - y0;
    const uchar *row0 = image_.ptr<uchar>(y0) + x0;
    const uchar *row1 = row0 + image_.step[0];
    const double top = row0[0] + fx * (row0[1] - row0[0]);
    const double bottom = row1[0] + fx * (row1[1] - row1[0]);
    return top + fy * (bottom - top);
  }

private:
  cv::Mat image_;
};

}  // namespace vservo
