// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Reading the colour images the simulator puts on its planes (marker artwork, background).

#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace vservo {

/// The image at `path` (features/ImageInput.h: png, jpg, ppm, pgm, bmp, tif). `what` names the
/// image in errors ("marker texture", "background image"); throws std::runtime_error when the
/// file is missing, a directory, unreadable, smaller than 2 x 2 or larger than 10000 pixels a side.
vpImage<vpRGBa> read_colour_image(const std::string &path, const std::string &what);

}  // namespace vservo
