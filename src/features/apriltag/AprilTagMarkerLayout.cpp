// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/apriltag/AprilTagMarkerLayout.h>

#include <vservo/features/MarkerGeometry.h>

namespace vservo::apriltag_marker {

std::array<cv::Point2d, 4> reference_points()
{
  const double cell_px = kArtworkSizePx / static_cast<double>(kTagCells);
  const int border_cells = (kTagCells - kBlackSquareCells) / 2;
  // Cell k covers the artwork pixels k * cell_px .. (k + 1) * cell_px - 1, whose outer edges
  // lie half a pixel beyond their centres.
  const double from = border_cells * cell_px - 0.5;
  const double to = (border_cells + kBlackSquareCells) * cell_px - 0.5;
  return {cv::Point2d(from, to), cv::Point2d(to, to), cv::Point2d(to, from), cv::Point2d(from, from)};
}

}  // namespace vservo::apriltag_marker
