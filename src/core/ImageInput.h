// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Reading one image file (a frame, a marker artwork, a background, a texture reference) the
// same way everywhere: a directory, an empty file, a file that is not the format its
// extension says or a truncated PNG/JPEG is named as such, the decoders' own console output
// is kept off the terminal, and an image absurdly large for a texture is refused.

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace vservo {

/// True for the file extensions read as single images (png, jpg, jpeg, ppm, pgm, bmp, tif, tiff).
bool is_image_file_name(const std::filesystem::path &path);

/// The image at `path` as 8-bit BGR; empty with `error` set ("is a directory", "empty file
/// (0 bytes)", "a FIFO (named pipe), not a regular file", "not a PNG file (...)", "truncated PNG
/// (...)", "not a readable image (libpng error: ...)", ...) when it cannot be read. Data after the
/// end marker is accepted, as the image libraries accept it.
cv::Mat decode_image_file(const std::filesystem::path &path, std::string &error);

/// The same, throwing std::runtime_error "WHAT PATH: error"; also refuses images smaller than
/// 2 x 2 or larger than `max_side` pixels a side.
cv::Mat read_image_file(const std::filesystem::path &path, const std::string &what, int max_side = 10000);

}  // namespace vservo
