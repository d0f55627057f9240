// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Where each marker's reference points lie on its artwork, gathered from the detectors' own
// layouts (color/ColorMarkerLayout.h, linegrid/LineGridMarker.h, texture/TextureMarkerLayout.h,
// apriltag/AprilTagMarkerLayout.h): the one definition that the detectors, the project's
// artwork (src/sim/MarkerTextures) and the marker pose share.
//
// Artwork coordinates follow the OpenCV/ViSP convention: (0,0) is the centre of the
// top-left pixel, x right, y down; pixel (i, j) covers [j-0.5, j+0.5] x [i-0.5, i+0.5].

#include <array>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <vservo/features/MarkerKind.h>

namespace vservo {

/// The course artwork's side (Marker1..3.ppm, 1 mm per pixel on the 0.25 m plate): every
/// marker's reference points are defined on an artwork of this size.
constexpr int kArtworkSizePx = 250;

/// An artwork image and the marker's reference points p1..p4 and centre c on it, in the
/// order and with the definitions of ../shared/data/real/ground_truth/README.md.
struct MarkerArtwork {
  vpImage<vpRGBa> image;
  std::vector<cv::Point2d> reference_points;  ///< p1..p4, artwork pixels
  cv::Point2d center;                         ///< c, artwork pixels
};

/// p1..p4 of `kind` on an artwork of `artwork_size` pixels: defined on the
/// kArtworkSizePx x kArtworkSizePx artwork and scaled to other sizes.
std::array<cv::Point2d, 4> marker_reference_points(MarkerKind kind, const cv::Size &artwork_size);

/// Attaches the reference points of `kind` to `image` (marker_reference_points at its size);
/// c is the mean of p1..p4 (as in the ground truth).
MarkerArtwork with_reference_points(MarkerKind kind, vpImage<vpRGBa> image);

}  // namespace vservo
