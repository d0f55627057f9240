// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A cluttered background for the hard synthetic sequences: what a lab wall behind a marker
// looks like to a detector. Unlike draw_default_background() it has straight edges, lines,
// corners, saturated colours (red and blue too), discs and fine texture.

#include <cstdint>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace vservo {

/// 1280 x 1024, deterministic for a seed: the default background overlaid with a few hundred
/// random filled and outlined rectangles, discs, line segments and small checkerboards.
vpImage<vpRGBa> draw_cluttered_background(std::uint64_t seed = 7);

}  // namespace vservo
