// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/ParameterFile.h>

#include <vservo/core/DecimalNumber.h>

namespace vservo::parameter_file {
namespace {

void require(bool condition, const std::string &key, const std::string &what)
{
  if (!condition)
    throw YamlKeyError(key, what);
}

}  // namespace

void read_value(const cv::FileNode &node, const std::string &key, double &field)
{
  require(node.isReal() || node.isInt(), key, key + " must be a number");
  field = node.real();
}

void read_value(const cv::FileNode &node, const std::string &key, int &field)
{
  require(node.isInt(), key, key + " must be an integer");
  field = static_cast<int>(node);
}

void read_value(const cv::FileNode &node, const std::string &key, bool &field)
{
  require(node.isInt() && (static_cast<int>(node) == 0 || static_cast<int>(node) == 1), key, key + " must be 0 or 1");
  field = static_cast<int>(node) == 1;
}

void read_value(const cv::FileNode &node, const std::string &key, std::string &field)
{
  require(node.isString(), key, key + " must be a string");
  field = node.string();
}

void parse_value(const std::string &text, const std::string &key, double &field)
{
  const DecimalNumber number = parse_decimal(text);
  require(number.value.has_value(), key, key + ": " + number.problem);
  field = *number.value;
}

void parse_value(const std::string &text, const std::string &key, int &field)
{
  const WholeNumber number = parse_whole_number(text);
  require(number.value && *number.value >= -1000000000L && *number.value <= 1000000000L, key,
          key + " must be a whole number within +-1e9, got " + quoted_excerpt(text));
  field = static_cast<int>(*number.value);
}

void parse_value(const std::string &text, const std::string &key, bool &field)
{
  require(text == "0" || text == "1", key, key + " must be 0 or 1, got " + quoted_excerpt(text));
  field = text == "1";
}

void parse_value(const std::string &text, const std::string &, std::string &field) { field = text; }

}  // namespace vservo::parameter_file
