// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The colour marker's artwork (Marker1.ppm, 250x250) and the geometry that turns four disc
// centroids into the ordered reference points of the ground-truth README.

#include <array>
#include <optional>

#include <opencv2/core.hpp>

namespace vservo::color_marker {

/// Printed circle centres in artwork pixels, in reference order: p1 red, p2 the blue disc that
/// follows red clockwise, p3 diagonal from red, p4.
inline const std::array<cv::Point2d, 4> kArtworkPoints{
    cv::Point2d(70.036, 71.621), cv::Point2d(175.703, 71.630), cv::Point2d(175.696, 177.240),
    cv::Point2d(70.035, 177.253)};
/// Centre of the four disc centres.
inline const cv::Point2d kArtworkCentre(122.868, 124.436);
/// Printed disc radius in artwork pixels.
constexpr double kDiscRadius = 35.61;

/// Indices into `points` in reference order, starting with `red`, then clockwise as seen in
/// the image (x right, y down). nullopt unless the four points form a strictly convex
/// quadrilateral, the only layout the plate can produce seen from the front.
std::optional<std::array<int, 4>> clockwise_order(const std::array<cv::Point2d, 4> &points, int red);

/// H (3x3, h33 = 1) mapping the artwork to the image.
cv::Point2d apply(const cv::Matx33d &H, const cv::Point2d &artwork_point);

/// Centre and area of the ellipse that is the image of the artwork circle (centre, radius)
/// under H. Under perspective this centre differs from apply(H, centre).
struct ImageEllipse {
  cv::Point2d centre;
  double area;
};
ImageEllipse project_circle(const cv::Matx33d &H, const cv::Point2d &centre, double radius);

struct MarkerFit {
  std::array<cv::Point2d, 4> points;
  cv::Point2d centre;
  cv::Matx33d artwork_to_image;
};

/// The reference points and the centre where the artwork-to-image homography `H` puts them.
MarkerFit marker_fit(const cv::Matx33d &H);

/// From the four measured disc centroids (ellipse centres) in reference order: the homography
/// and the projected circle centres. With `correct_perspective`, each centroid is moved by the
/// centroid-vs-centre offset that the current H predicts for its disc, and H is refitted
/// (two rounds: the offset is < 1 px and changes H very little). nullopt when no homography fits.
std::optional<MarkerFit> fit_marker(const std::array<cv::Point2d, 4> &centroids, bool correct_perspective);

}  // namespace vservo::color_marker
