// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// How result files write a number: the shortest text that reads back as the same double
// (std::to_chars), so that a file carries no digits beyond what identifies the value
// (0.819, not 0.81899999999999995), and rounding noise around zero (-5.55e-15) written as 0.

#include <string>

namespace vservo {

/// Below this magnitude a value is rounding noise around zero and written as 0.
constexpr double kWrittenAsZero = 1e-12;

/// `value` in its shortest round-trip form ("0.819", "1e-05", "-1.5707963267948966"); 0 for
/// |value| < kWrittenAsZero. Throws std::invalid_argument for NaN or an infinity: a result
/// file holds finite numbers only.
std::string shortest_number(double value);

}  // namespace vservo
