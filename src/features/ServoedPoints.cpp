// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/ServoedPoints.h>

#include <stdexcept>

namespace vservo {
namespace {

constexpr int kCentreIndex = 4;

}  // namespace

std::vector<int> servo_point_indices(int points)
{
  switch (points) {
  case 1:
    return {kCentreIndex};
  case 2:
    return {0, 2};
  case 3:
    return {0, 1, 3};
  case 4:
    return {0, 1, 2, 3};
  default:
    throw std::invalid_argument("number of servoed points must be 1, 2, 3 or 4, got " + std::to_string(points));
  }
}

ServoedPoints servoed_marker_points(const MarkerArtwork &artwork, const Plate &plate, int points)
{
  const char *const names[] = {"p1", "p2", "p3", "p4", "c"};
  ServoedPoints out;
  out.detection_indices = servo_point_indices(points);
  for (const int i : out.detection_indices) {
    const cv::Point2d &art =
        i == kCentreIndex ? artwork.center : artwork.reference_points.at(static_cast<std::size_t>(i));
    out.names.emplace_back(names[i]);
    out.in_marker.push_back(plate_point(plate, art));
  }
  return out;
}

std::vector<vpImagePoint> servoed_pixels(const MarkerDetection &detection, const ServoedPoints &points)
{
  std::vector<vpImagePoint> pixels;
  for (const int i : points.detection_indices)
    pixels.push_back(i == kCentreIndex ? detection.center : detection.points.at(static_cast<std::size_t>(i)));
  return pixels;
}

}  // namespace vservo
