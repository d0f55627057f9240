// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/Statistics.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace vservo {
namespace {

void require_values(const std::vector<double> &values, const char *statistic)
{
  if (values.empty())
    throw std::invalid_argument(std::string(statistic) + " of an empty list");
}

}  // namespace

double median(std::vector<double> values)
{
  require_values(values, "median");
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

double percentile(std::vector<double> values, double q)
{
  require_values(values, "percentile");
  std::sort(values.begin(), values.end());
  const double position = q / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double t = position - static_cast<double>(below);
  return values[below] + t * (values[above] - values[below]);
}

}  // namespace vservo
