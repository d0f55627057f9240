// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A stripe's cross-section measured by its ink rather than its edges: motion blur and defocus
// spread a thin line's darkness over many pixels and lower its peak, but they keep its mass
// (the integral of the darkness across it) and, being symmetric, its centroid. This is what the
// line-grid detector's robust pass (LineGridDetector) reads when the edges are gone.

#include <optional>
#include <vector>

#include <vservo/features/linegrid/GreySampler.h>
#include <vservo/features/linegrid/LineGridGeometry.h>

namespace vservo {

/// What the appearance test and the refinement read of a stripe: its peak darkness and its two
/// edges (the sharp pass), or its ink and the ink's centroid (the robust pass).
enum class StripeReading { edges, ink };

/// One cut across a stripe's image, offsets along StripeSection::normal from its centre.
struct StripeInk {
  double centroid = 0.0;   ///< the darkness's centroid, image px
  double ink_width = 0.0;  ///< integral of (plate - grey) / plate across the cut, image px
  double peak = 0.0;       ///< the largest (plate - grey) / plate
  double plate = 0.0;      ///< the plate's grey at the centroid (the line between both sides' levels)

  /// The blurred stripe's equivalent width, image px: a sharp stripe's width, a Gaussian's
  /// 2.5 sigma, a straight motion's length.
  double spread() const { return peak > 0.0 ? ink_width / peak : 0.0; }
};

/// The ink within `reach` image px of offset `around` on the cut `s`, against the plate read
/// just beyond the reach on both sides (a straight line between them: illumination gradients).
/// nullopt when a sample leaves the image, the plate is black, the two sides differ by more than
/// a quarter of the brighter one (an object's border, not a line on the plate), or there is no
/// darkness.
std::optional<StripeInk> cut_ink(const GreySampler &image, const StripeSection &s, double around, double reach,
                                 std::vector<double> &scratch);

/// cut_ink re-centred on its own centroid `rounds` times (at most), the reach unchanged: the
/// centroid of a window that is off-centre is pulled towards the window's middle.
std::optional<StripeInk> centred_ink(const GreySampler &image, const StripeSection &s, double around, double reach,
                                     int rounds, std::vector<double> &scratch);

}  // namespace vservo
