// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/linegrid/LineGridMarker.h>

namespace vservo {
namespace {

// The course's lines stop 1.8 px short of the plate's edges, which lie at -0.5 and 249.5
// (measured on Marker2a/2b).
void set_course_line_extent(LineGridMarker &marker)
{
  marker.line_begin = 1.3;
  marker.line_end = 247.7;
}

}  // namespace

std::array<cv::Point2d, 4> LineGridMarker::reference_points() const
{
  const double left = stripes[reference_stripes[0]].center;
  const double top = stripes[reference_stripes[1]].center;
  const double right = stripes[reference_stripes[2]].center;
  const double bottom = stripes[reference_stripes[3]].center;
  return {cv::Point2d(left, top), cv::Point2d(right, top), cv::Point2d(right, bottom), cv::Point2d(left, bottom)};
}

cv::Point2d LineGridMarker::center() const
{
  cv::Point2d sum(0.0, 0.0);
  for (const cv::Point2d &p : reference_points())
    sum += p;
  return sum * 0.25;
}

const Stripe &LineGridMarker::side_stripe(int k) const
{
  static constexpr std::array<int, 4> kSideToReference = {1, 2, 3, 0};
  return stripes[reference_stripes[kSideToReference[k]]];
}

LineGridMarker thin_line_marker()
{
  LineGridMarker marker;
  marker.name = "thinline";
  constexpr double kWidth = 2.0;
  marker.stripes = {{true, 36.503, kWidth},  {true, 71.72, kWidth},    {true, 212.497, kWidth},
                    {false, 36.503, kWidth}, {false, 212.497, kWidth}};
  marker.reference_stripes = {0, 3, 2, 4};
  set_course_line_extent(marker);
  return marker;
}

LineGridMarker thick_line_marker()
{
  LineGridMarker marker;
  marker.name = "thickline";
  constexpr double kThin = 6.9;
  marker.stripes = {{true, 0.5 * (34.26 + 69.72), 69.72 - 34.26},
                    {true, 212.54, kThin},
                    {false, 36.46, kThin},
                    {false, 212.54, kThin}};
  marker.reference_stripes = {0, 2, 1, 3};
  set_course_line_extent(marker);
  return marker;
}

}  // namespace vservo
