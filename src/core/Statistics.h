// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Order statistics of a list of measurements.

#include <vector>

namespace vservo {

/// The element at n / 2 of the sorted values: the middle one, or the upper of the two middle
/// ones for an even count (always one of the values, never an average). Throws
/// std::invalid_argument for an empty list.
double median(std::vector<double> values);

/// The q-th percentile (q in 0..100) by linear interpolation between the sorted values: at
/// position q / 100 (n - 1). percentile(values, 50) averages the two middle values of an even
/// count. Throws std::invalid_argument for an empty list.
double percentile(std::vector<double> values, double q);

}  // namespace vservo
