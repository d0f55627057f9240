#pragma once
// Reading a detector's plain parameter struct from a YAML file (cv::FileStorage) and from
// command-line overrides ("key" -> "text"), through one list of (name, field) pairs that the
// struct's module provides as `for_each_field(params, visit)`.
//
// Supported field types: double, int, bool (0/1), std::string.

#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace vservo {

/// Settings by parameter name that replace the YAML (or default) values, e.g. from the
/// command line: {"reference", "Marker3.ppm"}, {"tag_id", "3"}.
using ParameterOverrides = std::map<std::string, std::string>;

namespace parameter_file {

void read_value(const cv::FileNode &node, const std::string &key, double &field);
void read_value(const cv::FileNode &node, const std::string &key, int &field);
void read_value(const cv::FileNode &node, const std::string &key, bool &field);
void read_value(const cv::FileNode &node, const std::string &key, std::string &field);

void parse_value(const std::string &text, const std::string &key, double &field);
void parse_value(const std::string &text, const std::string &key, int &field);
void parse_value(const std::string &text, const std::string &key, bool &field);
void parse_value(const std::string &text, const std::string &key, std::string &field);

}  // namespace parameter_file

/// Reads `path` into `params` (keys not in the file keep their values). `what` names the
/// file's role in messages ("texture-marker config"). Throws std::runtime_error naming the
/// file and the key for a missing file, an unknown key or a value of the wrong type.
template <class Params, class ForEachField>
void read_parameter_file(const std::string &path, const std::string &what, Params &params, ForEachField for_each_field)
{
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(what + " " + path + ": no such file");
  try {
    const cv::FileStorage storage(path, cv::FileStorage::READ);
    const cv::FileNode root = storage.root();
    if (!root.isMap())
      throw std::invalid_argument("expected a YAML map of parameter: value lines");
    std::set<std::string> known;
    for_each_field(params, [&](const char *key, auto &field) {
      known.insert(key);
      const cv::FileNode node = root[key];
      if (!node.empty())
        parameter_file::read_value(node, key, field);
    });
    for (const cv::FileNode &node : root)
      if (!known.count(node.name()))
        throw std::invalid_argument("unknown parameter '" + node.name() + "'");
  } catch (const cv::Exception &e) {
    throw std::runtime_error(what + " " + path + ": not a valid OpenCV YAML file (it must start with %YAML:1.0): " +
                             e.err);
  } catch (const std::invalid_argument &e) {
    throw std::runtime_error(what + " " + path + ": " + e.what());
  }
}

/// Applies `overrides` to `params`; throws std::invalid_argument for an unknown key or a
/// value that does not parse as the field's type (the message names the key and `what`).
template <class Params, class ForEachField>
void apply_overrides(const ParameterOverrides &overrides, const std::string &what, Params &params,
                     ForEachField for_each_field)
{
  std::set<std::string> used;
  for_each_field(params, [&](const char *key, auto &field) {
    const auto it = overrides.find(key);
    if (it != overrides.end()) {
      parameter_file::parse_value(it->second, key, field);
      used.insert(key);
    }
  });
  for (const auto &[key, value] : overrides)
    if (!used.count(key))
      throw std::invalid_argument(what + " has no parameter '" + key + "'");
}

/// The one way a detector's parameters are made: `params` (the defaults), then the file at
/// `path` when given, then the command-line `overrides`, then `validate` (which throws
/// std::invalid_argument). Errors are std::runtime_error naming the file, or `marker` (e.g.
/// "colour marker") without one; `config` names the file's role ("colour-marker config").
template <class Params, class ForEachField, class Validate>
Params load_parameters(Params params, const std::string &path, const std::string &config, const std::string &marker,
                       const ParameterOverrides &overrides, ForEachField for_each_field, Validate validate)
{
  if (!path.empty())
    read_parameter_file(path, config, params, for_each_field);
  try {
    apply_overrides(overrides, "the " + marker, params, for_each_field);
    validate(params);
  } catch (const std::invalid_argument &e) {
    throw std::runtime_error((path.empty() ? marker : config + " " + path) + ": " + e.what());
  }
  return params;
}

/// Field-by-field equality of two parameter structs (numbers at full precision).
template <class Params, class ForEachField>
bool same_parameters(const Params &a, const Params &b, ForEachField for_each_field)
{
  std::ostringstream text_a, text_b;
  text_a.precision(17);
  text_b.precision(17);
  for_each_field(a, [&](const char *key, const auto &field) { text_a << key << '=' << field << ';'; });
  for_each_field(b, [&](const char *key, const auto &field) { text_b << key << '=' << field << ';'; });
  return text_a.str() == text_b.str();
}

}  // namespace vservo
