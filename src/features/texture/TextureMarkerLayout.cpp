// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/texture/TextureMarkerLayout.h>

namespace vservo::texture_marker {

std::array<cv::Point2d, 5> artwork_points(const cv::Size &artwork_size)
{
  const double w = artwork_size.width, h = artwork_size.height;
  return {cv::Point2d(0, 0), cv::Point2d(w, 0), cv::Point2d(w, h), cv::Point2d(0, h), cv::Point2d(w / 2, h / 2)};
}

}  // namespace vservo::texture_marker
