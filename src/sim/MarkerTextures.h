// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The artwork of every marker the project detects, drawn by the project's own code from each
// marker's definition in src/features (MarkerGeometry.h and the detectors' layouts), with the
// marker's reference points on it.
//
// The artworks are kArtworkSizePx x kArtworkSizePx pixels (1 mm per pixel on the 0.25 m
// plate), in the artwork coordinates of MarkerGeometry.h.

#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <vservo/features/MarkerGeometry.h>
#include <vservo/features/MarkerKind.h>

namespace vservo {

/// Green plate, a red disc at p1 and blue ones at p2..p4, of the colour marker's printed
/// radius (features/color/ColorMarkerLayout.h).
vpImage<vpRGBa> draw_color_marker();
/// Black stripes on white where thin_line_marker() puts them (features/linegrid/LineGridMarker.h).
vpImage<vpRGBa> draw_thinline_marker();
/// Black stripes on white where thick_line_marker() puts them.
vpImage<vpRGBa> draw_thickline_marker();
/// AprilTag 36h11 `id` from the apriltag library, its cells filling the artwork
/// (features/apriltag/AprilTagMarkerLayout.h); its reference points are the black square's
/// corners in the library's order (bottom-left, bottom-right, top-right, top-left for the
/// upright tag).
vpImage<vpRGBa> draw_apriltag_marker(int id = 0);

/// The project's own artwork for `kind`, or the image at `texture_path` when it is not empty
/// (for `texture` the default is default_texture_reference(), TextureMarkerDetector.h).
/// Throws naming an unreadable file.
MarkerArtwork make_marker_artwork(MarkerKind kind, const std::string &texture_path = "");

}  // namespace vservo
