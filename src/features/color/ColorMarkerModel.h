// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The colour marker's model fitted to fewer than four discs, and the checks of a fitted model
// against the image: what lets a plate with a disc hidden or out of view still give all four
// reference points, and what keeps a wrong fit from being reported.

#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/features/color/ColorSegmentation.h>
#include <vservo/features/color/DiscBlob.h>

namespace vservo::color_marker {

/// A measured disc and the artwork disc it is taken for (0 = red p1, 1..3 = p2..p4).
struct DiscMatch {
  DiscBlob disc;
  int artwork_index = 0;
};

/// The homography from three discs: their centres fix an affine map, and their areas the
/// perspective, since a homography scales area by det(H) / w^3 at a point whose projective
/// depth is w (w is linear in the artwork coordinates). Like fit_marker, the ellipse
/// centroids are corrected for the perspective bias. nullopt for a degenerate triple or a
/// model that turns the plate over.
std::optional<MarkerFit> fit_three_discs(const std::array<DiscMatch, 3> &discs, bool correct_perspective);

/// Largest distance (px) between a disc's measured centre and where the model fitted to the
/// other three puts it, over the four discs in reference order: a disc whose centroid an
/// occluder or a look-alike moved does not agree with the plane of the other three.
double leave_one_out_residual(const std::array<DiscBlob, 4> &ordered, bool correct_perspective);

/// How the image agrees with the artwork placed by a fitted homography, on samples of the
/// artwork away from colour edges (so that blur leaves them their colour): `agree` samples
/// show the artwork's class, `disagree` another marker class (plate where a disc should be, red
/// for blue, ...), `unknown` neither (an occluder, a shadow, the background), `outside` fall
/// outside the image.
struct AppearanceScore {
  int agree = 0, disagree = 0, unknown = 0, outside = 0;
  /// The same counts of the samples inside each disc (in reference order), in the image.
  std::array<int, 4> disc_samples{}, disc_disagree{};
};
AppearanceScore appearance(const cv::Mat &image, const cv::Matx33d &artwork_to_image, const ColorClassifier &classify);

/// Whether H shows the plate as a view can: convex, the artwork's orientation, no corner
/// angle sharper than 25 degrees (a tilt beyond about 80 degrees).
bool plausible_plate(const cv::Matx33d &artwork_to_image);

/// The fit refined with the plate's measured corners (ColorPlateEdges.h) beside the discs:
/// the weighted least-squares homography of at least six correspondences, the four corners
/// among them, each disc within 0.5 px of it and each corner within 1 px (the worst dropped
/// while enough remain). nullopt when fewer agree.
std::optional<MarkerFit> refine_with_plate_corners(const cv::Mat &image, const MarkerFit &fit,
                                                   const std::vector<DiscMatch> &discs, const ColorClassifier &classify,
                                                   bool correct_perspective);

/// Fraction of the plate's area (the artwork square) that H puts inside an image of `size`.
double plate_fraction_in_view(const cv::Matx33d &artwork_to_image, const cv::Size &size);

}  // namespace vservo::color_marker
