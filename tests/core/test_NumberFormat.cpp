// SPDX-License-Identifier: GPL-2.0-or-later
// The number form of the result files: the shortest text that reads back as the same double,
// rounding noise around zero as 0, non-finite values refused.
#include <vservo/core/NumberFormat.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace vservo {
namespace {

TEST(NumberFormat, WritesTheShortestTextOfTheValue)
{
  EXPECT_EQ(shortest_number(0.819), "0.819");
  EXPECT_EQ(shortest_number(-0.0315), "-0.0315");
  EXPECT_EQ(shortest_number(1.649), "1.649");
  EXPECT_EQ(shortest_number(-1.5707963267948966), "-1.5707963267948966");
  EXPECT_EQ(shortest_number(2.0), "2");
  EXPECT_EQ(shortest_number(0.1 + 0.2), "0.30000000000000004");  // not 0.3: another double
}

TEST(NumberFormat, NoiseAroundZeroIsWrittenAsZero)
{
  EXPECT_EQ(shortest_number(-5.55e-15), "0");
  EXPECT_EQ(shortest_number(0.0), "0");
  EXPECT_EQ(shortest_number(-0.0), "0");
  EXPECT_EQ(shortest_number(9.99e-13), "0");
  EXPECT_EQ(shortest_number(kWrittenAsZero), "1e-12");
  EXPECT_EQ(shortest_number(-2e-12), "-2e-12");
}

TEST(NumberFormat, EveryValueReadsBackExactly)
{
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(-11.0, 300.0);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double value = mantissa(random) * std::pow(10.0, exponent(random));
    if (std::abs(value) < kWrittenAsZero)
      continue;
    const std::string text = shortest_number(value);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << text;
    EXPECT_LE(text.size(), 24u) << text;
  }
}

TEST(NumberFormat, RefusesNonFiniteValues)
{
  EXPECT_THROW(shortest_number(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(shortest_number(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
