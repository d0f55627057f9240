// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The one reader of numbers written as text, for every command-line option and every input
// file: plain decimal notation only. strtod and cv::FileStorage also accept hexadecimal
// ("0x10"), octal ("010" in YAML), "inf", "nan" and leading blanks, none of which a user means
// when writing a time step or a coordinate.

#include <optional>
#include <string>

namespace vservo {

/// A number read from text, or why the text is not one.
struct DecimalNumber {
  std::optional<double> value;
  /// Empty when `value` is set, else e.g. "expected a decimal number, got '0x10'",
  /// "'1e999' is too large (overflow)", "'1e-999' is too close to 0 (underflow)".
  std::string problem;
};

/// `[+-]digits[.digits][(e|E)[+-]digits]` (".5" and "5." too), and nothing else: no blanks,
/// no hexadecimal, no inf or nan. A value beyond the double range is an overflow, a nonzero
/// value that rounds to 0 or below the smallest normal double an underflow.
DecimalNumber parse_decimal(const std::string &text);

/// A whole number: `[+-]digits`, within `long`'s range ("1.0" and "1e3" are not whole numbers).
struct WholeNumber {
  std::optional<long> value;
  std::string problem;
};
WholeNumber parse_whole_number(const std::string &text);

/// True when `text` has the shape of a number (a digit first, or a sign or a point and then a
/// digit), so that a reader can tell a mistyped number from a word.
bool looks_numeric(const std::string &text);

}  // namespace vservo
