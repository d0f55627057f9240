// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Lists of words in help texts and messages.

#include <string>
#include <vector>

namespace vservo {

/// Joins {"color", "texture"} into "color, texture" (or "color|texture" with separator "|").
std::string join_list(const std::vector<std::string> &items, const std::string &separator = ", ");

}  // namespace vservo
