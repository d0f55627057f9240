#include "features/ParameterFile.h"

#include <cmath>
#include <cstdlib>

namespace vservo::parameter_file {
namespace {

void require(bool condition, const std::string &what)
{
  if (!condition)
    throw std::invalid_argument(what);
}

}  // namespace

void read_value(const cv::FileNode &node, const std::string &key, double &field)
{
  require(node.isReal() || node.isInt(), key + " must be a number");
  field = node.real();
}

void read_value(const cv::FileNode &node, const std::string &key, int &field)
{
  require(node.isInt(), key + " must be an integer");
  field = static_cast<int>(node);
}

void read_value(const cv::FileNode &node, const std::string &key, bool &field)
{
  require(node.isInt() && (static_cast<int>(node) == 0 || static_cast<int>(node) == 1), key + " must be 0 or 1");
  field = static_cast<int>(node) == 1;
}

void read_value(const cv::FileNode &node, const std::string &key, std::string &field)
{
  require(node.isString(), key + " must be a string");
  field = node.string();
}

void parse_value(const std::string &text, const std::string &key, double &field)
{
  char *end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  require(!text.empty() && end == text.c_str() + text.size() && std::isfinite(value),
          key + " must be a number, got '" + text + "'");
  field = value;
}

void parse_value(const std::string &text, const std::string &key, int &field)
{
  char *end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  require(!text.empty() && end == text.c_str() + text.size() && value >= -1000000000L && value <= 1000000000L,
          key + " must be an integer, got '" + text + "'");
  field = static_cast<int>(value);
}

void parse_value(const std::string &text, const std::string &key, bool &field)
{
  require(text == "0" || text == "1", key + " must be 0 or 1, got '" + text + "'");
  field = text == "1";
}

void parse_value(const std::string &text, const std::string &, std::string &field) { field = text; }

}  // namespace vservo::parameter_file
