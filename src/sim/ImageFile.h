#pragma once
// Reading the colour images the simulator puts on its planes (marker artwork, background).

#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace vservo {

/// The image at `path` (any format vpImageIo reads). `what` names the image in errors
/// ("marker texture", "background image"); throws std::runtime_error when the file is
/// missing, unreadable or smaller than 2 x 2 pixels.
vpImage<vpRGBa> read_colour_image(const std::string &path, const std::string &what);

}  // namespace vservo
