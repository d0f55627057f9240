// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/MarkerDetector.h>

#include <algorithm>
#include <cmath>

#include <visp3/core/vpImageConvert.h>

namespace vservo {
namespace {

cv::Rect search_region(const MarkerDetection &previous, const cv::Size &image_size)
{
  double u_min = previous.center.get_u(), u_max = u_min;
  double v_min = previous.center.get_v(), v_max = v_min;
  for (const vpImagePoint &p : previous.points) {
    u_min = std::min(u_min, p.get_u());
    u_max = std::max(u_max, p.get_u());
    v_min = std::min(v_min, p.get_v());
    v_max = std::max(v_max, p.get_v());
  }
  const double margin = MarkerDetector::kTrackingMargin * std::max(u_max - u_min, v_max - v_min) + 16.0;
  const cv::Rect wanted(cv::Point(static_cast<int>(std::floor(u_min - margin)),
                                  static_cast<int>(std::floor(v_min - margin))),
                        cv::Point(static_cast<int>(std::ceil(u_max + margin)),
                                  static_cast<int>(std::ceil(v_max + margin))));
  return wanted & cv::Rect(cv::Point(0, 0), image_size);
}

MarkerDetection shifted(MarkerDetection detection, const cv::Point &offset)
{
  const vpImagePoint shift(offset.y, offset.x);
  for (vpImagePoint &p : detection.points)
    p += shift;
  detection.center += shift;
  if (detection.artwork_to_image) {
    const cv::Matx33d translate(1, 0, offset.x, 0, 1, offset.y, 0, 0, 1);
    detection.artwork_to_image = translate * *detection.artwork_to_image;
  }
  return detection;
}

/// Whether every point of `local` (found in `region`) that lies outside the region lies
/// outside the whole image too: the region then saw all of the plate that the frame shows.
bool cut_only_by_the_image(const MarkerDetection &local, const cv::Rect &region, const cv::Size &image_size)
{
  for (std::size_t k = 0; k < local.points.size(); ++k) {
    const cv::Point2d in_frame(local.points[k].get_u() + region.x, local.points[k].get_v() + region.y);
    if (!local.inside[k] && in_image(in_frame, image_size))
      return false;
  }
  return true;
}

}  // namespace

MarkerDetection MarkerDetector::search_around(const cv::Mat &image, const MarkerDetection &previous)
{
  if (previous.found && !previous.points.empty()) {
    const cv::Rect region = search_region(previous, image.size());
    if (region.area() > 0 && region.area() < image.size().area()) {
      const MarkerDetection local = detect(image(region));
      if (local.found && cut_only_by_the_image(local, region, image.size())) {
        MarkerDetection detection = shifted(local, region.tl());
        update_inside(detection, image.size());
        return detection;
      }
    }
  }
  return MarkerDetection::not_found();
}

MarkerDetection MarkerDetector::track(const cv::Mat &image, const MarkerDetection &previous)
{
  MarkerDetection local = search_around(image, previous);
  return local.found ? local : detect(image);
}

MarkerDetection MarkerDetector::detect(const vpImage<vpRGBa> &image)
{
  cv::Mat bgr;
  vpImageConvert::convert(image, bgr);
  return detect(bgr);
}

}  // namespace vservo
