// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/TextList.h>

namespace vservo {

std::string join_list(const std::vector<std::string> &items, const std::string &separator)
{
  std::string text;
  for (const std::string &item : items)
    text += (text.empty() ? "" : separator) + item;
  return text;
}

}  // namespace vservo
