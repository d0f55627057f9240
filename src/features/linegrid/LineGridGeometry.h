// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// How a stripe of the artwork appears in the image under a homography: the small geometric
// helpers shared by the appearance test and the sub-pixel refinement.

#include <opencv2/core.hpp>

#include <vservo/core/Homography.h>
#include <vservo/features/linegrid/LineGridMarker.h>

namespace vservo {

/// The artwork point at `across` from the stripe's centreline and `along` its length
/// (for a vertical stripe: x = center + across, y = along).
cv::Point2d stripe_point(const Stripe &stripe, double across, double along);

/// A cut across a stripe's image at artwork position `along`: the centreline's image point,
/// the image normal (unit) and the two edges' offsets along it (left < right).
struct StripeSection {
  cv::Point2d center;
  cv::Point2d normal;
  double left = 0.0;
  double right = 0.0;
};
StripeSection stripe_section(const cv::Matx33d &H, const Stripe &stripe, double along);

/// Image pixels per artwork pixel around artwork point p (square root of the Jacobian's determinant).
double local_scale(const cv::Matx33d &H, const cv::Point2d &p);

/// The reference rectangle's span along a stripe: between the two reference stripes of the other family.
void reference_span(const LineGridMarker &marker, const Stripe &stripe, double &begin, double &end);

/// Half the artwork distance from `stripe` (one of marker.stripes) to its nearest parallel
/// neighbour's edge; infinity when it has none.
double half_gap(const LineGridMarker &marker, const Stripe &stripe);

/// True when artwork position `along` on `stripe` lies within `margin` of a stripe of the other family.
bool near_crossing(const LineGridMarker &marker, const Stripe &stripe, double along, double margin);

}  // namespace vservo
