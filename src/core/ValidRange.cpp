// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/ValidRange.h>

#include <cstdio>

namespace vservo {

std::string ValidRange::text() const
{
  char range[96];
  std::snprintf(range, sizeof range, "%.10g..%.10g%s%s", min, max, *unit ? " " : "", unit);
  return range;
}

}  // namespace vservo
