// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The classical line pipeline the line-grid detectors are timed against, on the whole frame:
// Canny -> probabilistic Hough -> all pairwise intersections -> the first plausible square.

#include <opencv2/core.hpp>

#include <vservo/features/MarkerDetection.h>

namespace vservo::bench {

/// The textbook detector of a line-grid marker: Canny (50, 150) on the grey full frame,
/// cv::HoughLinesP, every pair of segments crossing at more than 30 degrees intersected, and
/// the first two pairs of near-parallel segments whose four intersections form a convex
/// quadrilateral with sides 60..700 px and opposite sides within a factor 1.6. Points are
/// clockwise from the one nearest the image origin: the baseline cannot tell the orientation.
MarkerDetection classical_line_detect(const cv::Mat &bgr);

}  // namespace vservo::bench
