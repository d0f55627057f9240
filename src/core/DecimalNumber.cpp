// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/DecimalNumber.h>

#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <vservo/core/TextInput.h>

namespace vservo {
namespace {

bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

/// The end of a run of digits starting at `at`.
std::size_t digits_end(const std::string &text, std::size_t at)
{
  while (at < text.size() && digit(text[at]))
    ++at;
  return at;
}

/// True when `text` is exactly the decimal grammar; `mantissa_zero` tells whether every
/// mantissa digit is 0 (then the value is 0 whatever the exponent, never an underflow).
bool decimal_grammar(const std::string &text, bool &mantissa_zero)
{
  std::size_t at = 0;
  if (at < text.size() && (text[at] == '+' || text[at] == '-'))
    ++at;
  const std::size_t integer_end = digits_end(text, at);
  std::size_t mantissa_digits = integer_end - at;
  mantissa_zero = text.find_first_not_of("0", at) >= integer_end;
  at = integer_end;
  if (at < text.size() && text[at] == '.') {
    const std::size_t fraction_end = digits_end(text, at + 1);
    mantissa_digits += fraction_end - at - 1;
    mantissa_zero = mantissa_zero && text.find_first_not_of("0", at + 1) >= fraction_end;
    at = fraction_end;
  }
  if (mantissa_digits == 0)
    return false;
  if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
    ++at;
    if (at < text.size() && (text[at] == '+' || text[at] == '-'))
      ++at;
    const std::size_t exponent_end = digits_end(text, at);
    if (exponent_end == at)
      return false;
    at = exponent_end;
  }
  return at == text.size();
}

std::string quoted(const std::string &text) { return quoted_excerpt(text); }

}  // namespace

DecimalNumber parse_decimal(const std::string &text)
{
  bool mantissa_zero = false;
  if (!decimal_grammar(text, mantissa_zero))
    return {std::nullopt, "expected a decimal number, got " + quoted(text)};
  // std::from_chars is locale-independent (strtod would read "0,5" under a German locale)
  // but takes no leading '+'.
  const char *first = text.data() + (text[0] == '+' ? 1 : 0);
  double value = 0.0;
  const std::from_chars_result result = std::from_chars(first, text.data() + text.size(), value);
  const bool out_of_range = result.ec == std::errc::result_out_of_range;
  if (mantissa_zero)
    return {0.0, ""};
  if (out_of_range || !std::isfinite(value) || std::fabs(value) < DBL_MIN) {
    // from_chars leaves `value` untouched on a range error: tell overflow from underflow by
    // the magnitude strtod finds (HUGE_VAL or a tiny number); the grammar is checked already.
    const double magnitude = std::fabs(std::strtod(text.c_str(), nullptr));
    if (magnitude >= 1.0)
      return {std::nullopt, quoted(text) + " is too large (overflow: beyond 1.8e308)"};
    return {std::nullopt, quoted(text) + " is too close to 0 (underflow: below 2.2e-308)"};
  }
  return {value, ""};
}

WholeNumber parse_whole_number(const std::string &text)
{
  std::size_t at = (!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0;
  if (at == text.size() || digits_end(text, at) != text.size())
    return {std::nullopt, "expected a whole number, got " + quoted(text)};
  long value = 0;
  const char *first = text.data() + (text[0] == '+' ? 1 : 0);
  const std::from_chars_result result = std::from_chars(first, text.data() + text.size(), value);
  if (result.ec == std::errc::result_out_of_range)
    return {std::nullopt, quoted(text) + " is too large (overflow)"};
  return {value, ""};
}

bool looks_numeric(const std::string &text)
{
  std::size_t at = 0;
  if (at < text.size() && (text[at] == '+' || text[at] == '-'))
    ++at;
  if (at < text.size() && text[at] == '.')
    ++at;
  return at < text.size() && digit(text[at]);
}

}  // namespace vservo
