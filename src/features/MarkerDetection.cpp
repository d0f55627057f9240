// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/MarkerDetection.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vservo {

MarkerDetection MarkerDetection::not_found(const char *why)
{
  MarkerDetection detection;
  detection.reason = why;
  return detection;
}

bool in_image(const cv::Point2d &p, const cv::Size &size)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0 && p.y >= 0 && p.x <= size.width - 1 &&
         p.y <= size.height - 1;
}

double share_in_image(const std::vector<cv::Point2f> &corners, const cv::Size &size)
{
  const double area = cv::contourArea(corners);
  if (!(area > 0.0))
    return 0.0;
  const std::vector<cv::Point2f> frame{{-0.5f, -0.5f}, {size.width - 0.5f, -0.5f},
                                       {size.width - 0.5f, size.height - 0.5f}, {-0.5f, size.height - 0.5f}};
  std::vector<cv::Point2f> common;
  return std::clamp(static_cast<double>(cv::intersectConvexConvex(corners, frame, common)) / area, 0.0, 1.0);
}

MarkerDetection found_detection(const std::array<cv::Point2d, 4> &points, const cv::Point2d &centre,
                                const std::optional<cv::Matx33d> &artwork_to_image, const cv::Size &image_size)
{
  MarkerDetection detection;
  detection.found = true;
  for (const cv::Point2d &p : points)
    detection.points.emplace_back(p.y, p.x);
  detection.center = vpImagePoint(centre.y, centre.x);
  detection.artwork_to_image = artwork_to_image;
  update_inside(detection, image_size);
  return detection;
}

void update_inside(MarkerDetection &detection, const cv::Size &image_size)
{
  for (std::size_t k = 0; k < detection.inside.size(); ++k)
    detection.inside[k] = k < detection.points.size() &&
                          in_image({detection.points[k].get_u(), detection.points[k].get_v()}, image_size);
}

std::string inside_mask(const MarkerDetection &detection)
{
  if (!detection.found)
    return "";
  std::string mask;
  for (const bool in : detection.inside)
    mask += in ? '1' : '0';
  return mask;
}

}  // namespace vservo
