// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Images that vservo writes carry a tag saying so (PNG: a tEXt chunk "Software: vservo"; PPM: a
// "# vservo" comment; JPEG: a COM segment "vservo"), the same tag matplotlib writes into the
// plots (tools/vservo_csv.py). It is how a later run tells its own previous output, which it
// may replace, from a user's image of the same name, which it must not.

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo {

/// The image file extensions vservo writes: .png, .ppm, .jpg, .jpeg.
bool is_taggable_image_name(const std::filesystem::path &path);

/// `image` encoded in the format of `extension` (".png", ".ppm", ".jpg", ".jpeg") with the
/// vservo tag. Throws std::runtime_error for another extension or when encoding fails.
std::vector<unsigned char> encode_tagged_image(const cv::Mat &image, const std::string &extension);

/// Writes `image` to `path` (format from its extension) with the tag, under a temporary name
/// renamed into place when complete. Throws std::runtime_error naming the file.
void write_tagged_image(const std::filesystem::path &path, const cv::Mat &image);

/// True when `path` is a PNG, PPM or JPEG file carrying the vservo tag.
bool has_vservo_tag(const std::filesystem::path &path);

}  // namespace vservo
