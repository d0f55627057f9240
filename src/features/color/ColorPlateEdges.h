// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The colour marker's green plate outline measured in the image, and the homography of the
// plate refined with its corners: what fixes the perspective when a disc is hidden or out of
// view (three disc centres alone fix only an affine map well).

#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include <vservo/features/color/ColorSegmentation.h>

namespace vservo::color_marker {

/// The plate's corners, (0,0) (250,0) (250,250) (0,250) in the artwork, where the edges
/// measured near `artwork_to_image` meet; nullopt for a corner whose two edges could not both
/// be measured (hidden, out of view or lost in the background). An edge is measured by
/// profiles across it, every few pixels, of the plate's greenness (G / (R + G + B)): each
/// profile's crossing of the level halfway between plate and outside, where the plate side
/// is plate-coloured; a line is fitted to the crossings, those off it dropped.
std::array<std::optional<cv::Point2d>, 4> measure_plate_corners(const cv::Mat &image, const cv::Matx33d &artwork_to_image,
                                                                double search_px, const ColorClassifier &classify);

/// The artwork's corners in the order of measure_plate_corners.
std::array<cv::Point2d, 4> plate_corners_in_artwork();

}  // namespace vservo::color_marker
