// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// `vservo servo --desired FILE.csv`: the desired features from a detections CSV that
// `vservo detect` wrote while the marker was held where it should be. The first row with
// found = 1 is used; its raw points p1..p4 and c (not the undistorted ud_ columns), which is
// what the loop's own detections give.

#include <filesystem>
#include <string>

#include <visp3/core/vpCameraParameters.h>

#include <vservo/features/MarkerDetection.h>
#include <vservo/features/MarkerGeometry.h>

namespace vservo::cli {

/// The first found row of `path` as a detection. Throws std::runtime_error, one line naming
/// the file, when it is missing or not a detections CSV (the strict reader's "file:line:
/// expected ..."), has no found row, or when that row's points are not `marker`'s reference
/// points (`artwork` on its 250 mm plate) seen from the front by `camera`: no pose of the plate
/// reprojects them within 2 px. A detections CSV does not name its marker, so a marker whose
/// points make the same square as the given one's passes; the mirrored order of another
/// marker's points, a degenerate quadrilateral or points no plate pose explains do not.
MarkerDetection load_desired_detection(const std::filesystem::path &path, const std::string &marker,
                                       const MarkerArtwork &artwork, const vpCameraParameters &camera);

}  // namespace vservo::cli
