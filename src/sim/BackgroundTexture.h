// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The texture of the scene's background plane.

#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace vservo {

/// The project's own background: 1280 x 1024 smooth, low-saturation clutter at several
/// scales (no straight edges, no saturated colour, so no detector mistakes it for a marker
/// by construction). Deterministic.
vpImage<vpRGBa> draw_default_background();

/// The image at `path`, or draw_default_background() when `path` is empty. Throws naming the file.
vpImage<vpRGBa> load_background(const std::string &path);

}  // namespace vservo
