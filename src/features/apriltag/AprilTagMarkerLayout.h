// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The project's AprilTag marker: one tag of the 36h11 family filling the artwork, cell by
// cell, and its reference points there.

#include <array>

#include <opencv2/core.hpp>

namespace vservo::apriltag_marker {

/// A tag36h11 is 10 x 10 cells with its white border; its black square is the middle 8 x 8.
constexpr int kTagCells = 10;
constexpr int kBlackSquareCells = 8;

/// p1..p4 on the kArtworkSizePx artwork (MarkerGeometry.h) covered by the tag's cells: the
/// corners of the black square (the outer pixel edges of its cells) in AprilTagMarkerDetector's
/// order, for the upright tag bottom-left, bottom-right, top-right, top-left.
std::array<cv::Point2d, 4> reference_points();

}  // namespace vservo::apriltag_marker
