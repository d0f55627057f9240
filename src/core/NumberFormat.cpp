// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/NumberFormat.h>

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace vservo {

std::string shortest_number(double value)
{
  if (!std::isfinite(value))
    throw std::invalid_argument("a number to write is not finite (" + std::to_string(value) + ")");
  if (std::abs(value) < kWrittenAsZero)
    return "0";
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (result.ec != std::errc())
    throw std::logic_error("shortest_number: to_chars failed");
  return std::string(buffer, result.ptr);
}

}  // namespace vservo
