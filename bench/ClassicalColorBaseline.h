// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The classical colour-blob pipeline the colour-marker detector is timed against:
// HSV threshold -> morphological close/open -> contours -> moments, on the whole frame.

#include <opencv2/core.hpp>

#include <vservo/features/MarkerDetection.h>

namespace vservo::bench {

/// The textbook detector of marker 1 (fixed HSV ranges, 5x5 close then open, the largest red and
/// the three largest blue contours, centres from contour moments, ordered like the real detector).
MarkerDetection classical_color_detect(const cv::Mat &bgr);

}  // namespace vservo::bench
