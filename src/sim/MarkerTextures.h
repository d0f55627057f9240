#pragma once
// The artwork of every marker the project detects, drawn by the project's own code, with
// each marker's reference points in artwork pixel coordinates.
//
// Artwork coordinates follow the OpenCV/ViSP convention: (0,0) is the centre of the
// top-left pixel, x right, y down; pixel (i, j) covers [j-0.5, j+0.5] x [i-0.5, i+0.5].
// The course artwork is 250 x 250 px at 1 mm per pixel on the 0.25 m plate.

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace vservo {

enum class MarkerKind { color, thinline, thickline, texture, apriltag };

/// The command-line names: color, thinline, thickline, texture, apriltag.
std::vector<std::string> marker_kind_names();
/// Throws std::invalid_argument listing the valid names.
MarkerKind parse_marker_kind(const std::string &name);
std::string marker_kind_name(MarkerKind kind);

/// An artwork image and the marker's reference points p1..p4 and centre c on it, in the
/// order and with the definitions of ../shared/data/real/ground_truth/README.md.
struct MarkerArtwork {
  vpImage<vpRGBa> image;
  std::vector<cv::Point2d> reference_points;  ///< p1..p4, artwork pixels
  cv::Point2d center;                         ///< c, artwork pixels
};

constexpr int kArtworkSizePx = 250;

/// Green plate, discs of radius 35 px at (70, 71.5) red, (175.5, 71.5), (175.5, 177),
/// (70, 177) blue; p1 = red, then clockwise.
vpImage<vpRGBa> draw_color_marker();
/// Black lines 2 px wide on white at x = 36.503, 71.72, 212.497 and y = 36.503, 212.497.
vpImage<vpRGBa> draw_thinline_marker();
/// Black bar x = 34.26..69.72, lines 6.95 px wide at x = 212.54, y = 36.46 and 212.54, on white.
vpImage<vpRGBa> draw_thickline_marker();
/// AprilTag 36h11 `id` from the apriltag library, black square from 24.5 to 224.5 px; its
/// reference points are the black square's corners in the library's order (bottom-left,
/// bottom-right, top-right, top-left for the upright tag).
vpImage<vpRGBa> draw_apriltag_marker(int id = 0);

/// The textured marker's default picture, read at run time from visp-images-data.
std::string default_texture_path();

/// Attaches the reference points of `kind` to `image`. They are defined on the 250 x 250
/// artwork and scaled to other sizes; c is the mean of p1..p4 (as in the ground truth).
MarkerArtwork with_reference_points(MarkerKind kind, vpImage<vpRGBa> image);

/// The project's own artwork for `kind`, or the image at `texture_path` when it is not empty
/// (for `texture` the default is default_texture_path()). Throws naming an unreadable file.
MarkerArtwork make_marker_artwork(MarkerKind kind, const std::string &texture_path = "");

}  // namespace vservo
