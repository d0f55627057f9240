// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A plate carrying an artwork: where an artwork point lies on the plate. With the marker's
// reference points (MarkerGeometry.h) this places them in the marker frame, in metres.

#include <opencv2/core.hpp>
#include <visp3/core/vpColVector.h>

namespace vservo {

/// The marker plate's side (metres); its centre is the marker-frame origin.
constexpr double kMarkerPlateSizeM = 0.25;

/// A plate of `width_m` x `height_m` in the xy-plane of its frame, centred on the origin,
/// carrying an artwork of `artwork_size` pixels stretched over it. Pixel (i, j) covers
/// [j-0.5, j+0.5] x [i-0.5, i+0.5] in artwork coordinates, so the plate's edges are the
/// artwork's outer pixel edges.
///
/// Orientation: artwork x runs along the frame's +x, artwork y (down the picture) along the
/// frame's -y, i.e. the picture's top edge is at +y (the y-up texture convention). The
/// scene's marker and background frames both have +z towards the camera; with artwork y
/// along +y the camera would see the back of the print (mirrored, and culled by
/// vpImageSimulator). With this convention both read correctly from the camera: the
/// background upright, the marker turned by 180 degrees at the start pose.
struct Plate {
  cv::Size artwork_size;
  double width_m = kMarkerPlateSizeM;
  double height_m = kMarkerPlateSizeM;
};

/// The point of the plate (its frame, z = 0) under artwork coordinates `a`.
vpColVector plate_point(const Plate &plate, const cv::Point2d &a);

/// Artwork coordinates -> plate-frame (x, y, 1), as a 3x3 matrix.
cv::Matx33d artwork_to_plate(const Plate &plate);

}  // namespace vservo
