// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/ImageFile.h>

#include <visp3/core/vpImageConvert.h>

#include <vservo/core/ImageInput.h>

namespace vservo {

vpImage<vpRGBa> read_colour_image(const std::string &path, const std::string &what)
{
  vpImage<vpRGBa> image;
  vpImageConvert::convert(read_image_file(path, what), image);
  return image;
}

}  // namespace vservo
