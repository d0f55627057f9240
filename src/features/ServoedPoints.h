// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The points of the marker a servo task holds in the image: where they lie on the marker, their
// names in the logs, and which of a detection's points they are.

#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpImagePoint.h>

#include <vservo/features/MarkerDetection.h>
#include <vservo/features/MarkerGeometry.h>
#include <vservo/features/MarkerPlate.h>

namespace vservo {

struct ServoedPoints {
  std::vector<std::string> names;      ///< in the logs (p1..p4, c; t1..t3 for the tracking experiment)
  std::vector<vpColVector> in_marker;  ///< (x, y, z) in metres, the marker's (plate's) frame
  /// For each point, the detection's point it is (p1..p4 = 0..3, the centre c = 4); empty when
  /// no detector measures them (exact projections of arbitrary marker points).
  std::vector<int> detection_indices;

  std::size_t size() const { return in_marker.size(); }
};

/// The reference points servoed for `points` (indices into p1..p4 = 0..3, c = 4): 1 = the
/// marker centre c; 2 = p1 and p3 (the diagonal); 3 = p1, p2, p4 (an L spanning both plate
/// axes); 4 = p1..p4. Throws for any other count.
std::vector<int> servo_point_indices(int points);

/// The servoed points for `points` of a marker: their names (p1..p4, c), their place on
/// `plate` (z = 0) and their detection indices.
ServoedPoints servoed_marker_points(const MarkerArtwork &artwork, const Plate &plate, int points);

/// The detected pixels of `points` in a detection that has its four reference points.
std::vector<vpImagePoint> servoed_pixels(const MarkerDetection &detection, const ServoedPoints &points);

}  // namespace vservo
