// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/MarkerGeometry.h>

#include <stdexcept>

#include <vservo/features/apriltag/AprilTagMarkerLayout.h>
#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/features/linegrid/LineGridMarker.h>
#include <vservo/features/texture/TextureMarkerLayout.h>

namespace vservo {
namespace {

std::array<cv::Point2d, 4> course_artwork_points(MarkerKind kind)
{
  switch (kind) {
  case MarkerKind::color:
    return color_marker::kArtworkPoints;
  case MarkerKind::thinline:
    return thin_line_marker().reference_points();
  case MarkerKind::thickline:
    return thick_line_marker().reference_points();
  case MarkerKind::texture: {
    const std::array<cv::Point2d, 5> points = texture_marker::artwork_points(cv::Size(kArtworkSizePx, kArtworkSizePx));
    return {points[0], points[1], points[2], points[3]};
  }
  case MarkerKind::apriltag:
    return apriltag_marker::reference_points();
  }
  throw std::logic_error("unhandled marker kind");
}

}  // namespace

std::array<cv::Point2d, 4> marker_reference_points(MarkerKind kind, const cv::Size &artwork_size)
{
  const double sx = artwork_size.width / static_cast<double>(kArtworkSizePx);
  const double sy = artwork_size.height / static_cast<double>(kArtworkSizePx);
  std::array<cv::Point2d, 4> points = course_artwork_points(kind);
  for (cv::Point2d &p : points)
    p = cv::Point2d(p.x * sx, p.y * sy);
  return points;
}

MarkerArtwork with_reference_points(MarkerKind kind, vpImage<vpRGBa> image)
{
  const cv::Size size(static_cast<int>(image.getWidth()), static_cast<int>(image.getHeight()));
  MarkerArtwork artwork;
  artwork.image = std::move(image);
  cv::Point2d sum(0, 0);
  for (const cv::Point2d &p : marker_reference_points(kind, size)) {
    artwork.reference_points.push_back(p);
    sum += p;
  }
  artwork.center = sum / 4.0;
  return artwork;
}

}  // namespace vservo
