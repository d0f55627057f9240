// SPDX-License-Identifier: GPL-2.0-or-later
// core/Statistics.h against the sorted list: the median is its element n / 2, a percentile the
// linear interpolation between its neighbours; an empty list is refused.

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/core/Statistics.h>

namespace vservo {
namespace {

std::vector<double> shuffled(std::vector<double> values, unsigned seed)
{
  std::mt19937 rng(seed);
  std::shuffle(values.begin(), values.end(), rng);
  return values;
}

TEST(Statistics, MedianOfAnOddCountIsTheMiddleValue)
{
  EXPECT_EQ(median({7.0}), 7.0);
  EXPECT_EQ(median({3.0, -1.0, 2.0}), 2.0);
  EXPECT_EQ(median({5.0, 1.0, 4.0, 2.0, 3.0}), 3.0);
}

TEST(Statistics, MedianOfAnEvenCountIsTheUpperMiddleValue)
{
  EXPECT_EQ(median({2.0, 1.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 3.0);
}

TEST(Statistics, MedianIsTheSortedElementAtHalfTheCount)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> value(-100.0, 100.0);
  for (std::size_t n = 1; n <= 40; ++n) {
    std::vector<double> values(n);
    for (double &v : values)
      v = std::round(value(rng));  // repeated values too
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(median(shuffled(values, static_cast<unsigned>(n))), sorted[n / 2]) << n << " values";
  }
}

TEST(Statistics, PercentileInterpolatesTheSortedValues)
{
  const std::vector<double> values = shuffled({10.0, 20.0, 30.0, 40.0, 50.0}, 1);
  EXPECT_EQ(percentile(values, 0.0), 10.0);
  EXPECT_EQ(percentile(values, 100.0), 50.0);
  EXPECT_EQ(percentile(values, 50.0), 30.0);
  EXPECT_DOUBLE_EQ(percentile(values, 95.0), 48.0);  // position 3.8: 40 + 0.8 (50 - 40)
  EXPECT_DOUBLE_EQ(percentile(values, 10.0), 14.0);  // position 0.4
}

TEST(Statistics, PercentileFiftyOfAnEvenCountAveragesTheMiddleTwo)
{
  EXPECT_DOUBLE_EQ(percentile({4.0, 1.0, 3.0, 2.0}, 50.0), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0}, 50.0), 1.5);
  EXPECT_EQ(percentile({6.0}, 95.0), 6.0);
}

TEST(Statistics, EmptyListIsRefused)
{
  EXPECT_THROW(median({}), std::invalid_argument);
  EXPECT_THROW(percentile({}, 50.0), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
