// SPDX-License-Identifier: GPL-2.0-or-later
// The one decimal-number reader (core/DecimalNumber.h) that every option and file goes
// through, class by class, and the command line's handling of ranges and missing values.

#include <string>

#include <gtest/gtest.h>

#include <vservo/core/DecimalNumber.h>
#include <vservo/io/CommandLine.h>

namespace vservo {
namespace {

TEST(ReliabilityNumbers, PlainDecimalsAreRead)
{
  const std::pair<std::string, double> good[] = {
      {"0", 0.0},      {"-0", 0.0},     {"+1.5", 1.5},      {".5", 0.5},       {"5.", 5.0},
      {"1e3", 1000.0}, {"1E-3", 0.001}, {"-12.25", -12.25}, {"0e999", 0.0},    {"0.000e-999", 0.0},
      {"2.2250738585072014e-308", 2.2250738585072014e-308}, {"1.7976931348623157e308", 1.7976931348623157e308}};
  for (const auto &[text, value] : good) {
    const DecimalNumber n = parse_decimal(text);
    ASSERT_TRUE(n.value) << text << ": " << n.problem;
    EXPECT_EQ(*n.value, value) << text;
  }
}

TEST(ReliabilityNumbers, EveryOtherTextIsRefusedSayingWhy)
{
  const std::pair<std::string, std::string> bad[] = {
      {"", "expected a decimal number"},      {" 1", "expected a decimal number"},
      {"1 ", "expected a decimal number"},    {"0x10", "expected a decimal number"},
      {"1.5x", "expected a decimal number"},  {"nan", "expected a decimal number"},
      {"inf", "expected a decimal number"},   {"-inf", "expected a decimal number"},
      {"1e", "expected a decimal number"},    {"e5", "expected a decimal number"},
      {".", "expected a decimal number"},     {"+", "expected a decimal number"},
      {"1,5", "expected a decimal number"},   {"--1", "expected a decimal number"},
      {"1e999", "too large (overflow"},       {"-1e999", "too large (overflow"},
      {"1e-400", "too close to 0 (underflow"}, {"1e-310", "too close to 0 (underflow"},
  };
  for (const auto &[text, problem] : bad) {
    const DecimalNumber n = parse_decimal(text);
    EXPECT_FALSE(n.value) << "'" << text << "' was read as " << n.value.value_or(0);
    EXPECT_NE(n.problem.find(problem), std::string::npos) << text << ": " << n.problem;
  }
  EXPECT_EQ(parse_decimal(std::string("1\0" "2", 3)).problem, "expected a decimal number, got '1\\x002'");
}

TEST(ReliabilityNumbers, WholeNumbersAreDigitsOnly)
{
  EXPECT_EQ(parse_whole_number("12").value, 12);
  EXPECT_EQ(parse_whole_number("-3").value, -3);
  EXPECT_EQ(parse_whole_number("+4").value, 4);
  for (const char *text : {"1.0", "1e3", "0x1", "", " 5", "5 ", "-"})
    EXPECT_FALSE(parse_whole_number(text).value) << text;
  EXPECT_NE(parse_whole_number("99999999999999999999").problem.find("overflow"), std::string::npos);
}

TEST(ReliabilityNumbers, CommandLineNamesTheOptionOfAMissingValueAndOfARangeError)
{
  cli::CommandLine cl("test", "ranges");
  cl.value("dt", "S", "time step").within({0.001, 10, "s"}).value("out", "DIR", "output");
  try {
    cl.parse({"--dt", "--out", "x"});
    FAIL() << "a missing value was taken from the next option";
  } catch (const cli::UsageError &e) {
    EXPECT_NE(std::string(e.what()).find("--dt needs a value S"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got the option --out"), std::string::npos) << e.what();
  }
  cli::CommandLine ranged("test", "ranges");
  ranged.value("dt", "S", "time step").within({0.001, 10, "s"});
  ASSERT_TRUE(ranged.parse({"--dt", "20"}));
  try {
    ranged.number("dt");
    FAIL() << "20 is outside 0.001..10";
  } catch (const cli::UsageError &e) {
    EXPECT_EQ(std::string(e.what()), "test: --dt must be in 0.001..10 s (time step), got '20'");
  }
  EXPECT_NE(ranged.help().find("time step (required; 0.001..10 s)"), std::string::npos) << ranged.help();
}

}  // namespace
}  // namespace vservo
