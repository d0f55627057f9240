// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/YamlFile.h>

#include <cctype>
#include <sstream>
#include <vector>

#include <vservo/core/DecimalNumber.h>
#include <vservo/core/TextInput.h>

namespace vservo {
namespace {

std::string trim(const std::string &text)
{
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos)
    return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

/// The line without its comment (a '#' outside quotes).
std::string without_comment(const std::string &line)
{
  char quote = 0;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quote) {
      quote = c == quote ? 0 : quote;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, k);
    }
  }
  return line;
}

/// The scalars of a value: "[a, b]" gives a and b, anything else itself.
std::vector<std::string> scalars(const std::string &value)
{
  if (value.empty() || value.front() != '[')
    return {value};
  std::vector<std::string> items;
  std::stringstream inside(value.substr(1, value.find(']') == std::string::npos ? std::string::npos
                                                                                : value.find(']') - 1));
  for (std::string item; std::getline(inside, item, ',');)
    items.push_back(trim(item));
  return items;
}

bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

/// YAML's special floats: .inf, -.Inf, .NaN, ...
bool special_float(const std::string &scalar)
{
  const std::string unsigned_part = scalar.substr(!scalar.empty() && (scalar[0] == '+' || scalar[0] == '-') ? 1 : 0);
  for (const char *word : {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"})
    if (unsigned_part == word)
      return true;
  return false;
}

/// Why an unquoted scalar is not acceptable, or "".
std::string scalar_problem(const std::string &scalar)
{
  if (scalar.empty() || scalar.front() == '"' || scalar.front() == '\'')
    return "";
  if (special_float(scalar))
    return "expected a decimal number, got " + quoted_excerpt(scalar);
  if (!looks_numeric(scalar))
    return "";
  const DecimalNumber number = parse_decimal(scalar);
  if (!number.value)
    return number.problem.rfind("expected", 0) == 0
               ? quoted_excerpt(scalar) + " is neither a decimal number nor quoted text (write text in quotes)"
               : number.problem;
  const std::size_t first = scalar[0] == '+' || scalar[0] == '-' ? 1 : 0;
  if (scalar.size() > first + 1 && scalar[first] == '0' && digit(scalar[first + 1]))
    return "leading zero in " + quoted_excerpt(scalar) + " (YAML reads it as an octal number); leave it out";
  return "";
}

/// "(12): Missing ':'" (how OpenCV's parser reports) as line 12 and the text after it.
bool opencv_parse_error(const std::string &func, std::size_t &line, std::string &text)
{
  const std::size_t open = func.find('(');
  const std::size_t close = func.find("): ", open);
  if (open == std::string::npos || close == std::string::npos || close == open + 1 || close - open > 10)
    return false;
  const std::string digits = func.substr(open + 1, close - open - 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos)
    return false;
  line = std::stoul(digits);
  text = func.substr(close + 3);
  return true;
}

}  // namespace

YamlFile::YamlFile(const std::filesystem::path &path, const std::string &what) : name_(what + " " + path.string())
{
  std::string text = read_text_input(path, what);
  if (trim(text).empty())
    throw std::runtime_error(name_ + ":1: empty file; expected 'key: value' lines");
  check_values(text);
  // Without the %YAML first line OpenCV does not recognise the format; added, it shifts
  // OpenCV's line numbers by one.
  const bool has_directive = text.compare(0, 5, "%YAML") == 0;
  if (!has_directive)
    text = "%YAML:1.0\n" + text;
  try {
    storage_.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception &e) {
    std::size_t line = 0;
    std::string reason;
    if (opencv_parse_error(e.func, line, reason))
      throw std::runtime_error(name_ + ":" + std::to_string(has_directive || line < 2 ? line : line - 1) +
                               ": not valid YAML: " + quoted_excerpt(reason, 80));
    throw std::runtime_error(name_ + ": not valid YAML (" + e.err + ")");
  }
  if (!storage_.root().isMap())
    throw std::runtime_error(name_ + ":1: expected a YAML map of 'key: value' lines");
}

void YamlFile::check_values(const std::string &text)
{
  std::istringstream lines(text);
  std::size_t number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const std::string content = trim(without_comment(line));
    if (content.empty() || content.front() == '%' || content.front() == '-')
      continue;
    const std::size_t colon = content.find(':');
    if (colon == std::string::npos)
      continue;  // OpenCV's parser reports it, with its line
    const std::string key = trim(content.substr(0, colon));
    const auto [seen, inserted] = key_lines_.emplace(key, number);
    if (!inserted)
      throw std::runtime_error(name_ + ":" + std::to_string(number) + ": key " + quoted_excerpt(key) +
                               " appears twice (also on line " + std::to_string(seen->second) + ")");
    for (const std::string &scalar : scalars(trim(content.substr(colon + 1)))) {
      const std::string problem = scalar_problem(scalar);
      if (!problem.empty())
        throw std::runtime_error(name_ + ":" + std::to_string(number) + ": key " + quoted_excerpt(key) + ": " + problem);
    }
  }
}

std::string YamlFile::where(const std::string &key) const
{
  const auto it = key_lines_.find(key);
  return it == key_lines_.end() ? name_ : name_ + ":" + std::to_string(it->second);
}

void YamlFile::fail(const std::string &key, const std::string &what) const
{
  throw std::runtime_error(where(key) + ": " + what);
}

}  // namespace vservo
