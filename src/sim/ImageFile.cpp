#include "sim/ImageFile.h"

#include <filesystem>
#include <stdexcept>

#include <visp3/io/vpImageIo.h>

namespace vservo {

vpImage<vpRGBa> read_colour_image(const std::string &path, const std::string &what)
{
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(what + " '" + path + "' does not exist or is not a file");
  vpImage<vpRGBa> image;
  try {
    vpImageIo::read(image, path);
  } catch (const vpException &e) {
    throw std::runtime_error("cannot read " + what + " '" + path + "': " + e.getStringMessage());
  }
  if (image.getWidth() < 2 || image.getHeight() < 2)
    throw std::runtime_error(what + " '" + path + "' is smaller than 2 x 2 pixels");
  return image;
}

}  // namespace vservo
