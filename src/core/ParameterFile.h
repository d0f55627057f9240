// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Reading a detector's plain parameter struct from a YAML file (cv::FileStorage) and from
// command-line overrides ("key" -> "text"), through one list of (name, field) pairs that the
// struct's module provides as `for_each_field(params, visit)`.
//
// Supported field types: double, int, bool (0/1), std::string.

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include <vservo/core/TextInput.h>
#include <vservo/core/YamlFile.h>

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

/// Reads `file` into `params` (keys not in the file keep their values). Throws
/// std::runtime_error "WHAT PATH:LINE: ..." for an unknown key or a value of the wrong type.
template <class Params, class ForEachField>
void read_parameters(const YamlFile &file, Params &params, ForEachField for_each_field)
{
  const cv::FileNode root = file.root();
  std::set<std::string> known;
  try {
    for_each_field(params, [&](const char *key, auto &field) {
      known.insert(key);
      const cv::FileNode node = root[key];
      if (!node.empty())
        parameter_file::read_value(node, key, field);
    });
  } catch (const YamlKeyError &e) {
    file.fail(e.key(), e.what());
  }
  for (const cv::FileNode &node : root)
    if (!known.count(node.name()))
      file.fail(node.name(), "unknown parameter " + quoted_excerpt(node.name()));
}

/// The parameter a validation message starts with ("scan_step must be 1..16"), or "".
template <class Params, class ForEachField>
std::string parameter_named_in(const std::string &message, Params &params, ForEachField for_each_field)
{
  std::string found;
  for_each_field(params, [&](const char *key, const auto &) {
    const std::string name = key;
    if (found.empty() && message.compare(0, name.size(), name) == 0 &&
        (message.size() == name.size() || message[name.size()] == ' ' || message[name.size()] == ':'))
      found = name;
  });
  return found;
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
  std::optional<YamlFile> file;
  if (!path.empty()) {
    file.emplace(path, config);
    read_parameters(*file, params, for_each_field);
  }
  try {
    apply_overrides(overrides, "the " + marker, params, for_each_field);
    validate(params);
  } catch (const std::invalid_argument &e) {
    // A value from the file is placed at its line; one from the command line is not.
    const std::string key = parameter_named_in(e.what(), params, for_each_field);
    if (file && !overrides.count(key))
      file->fail(key, e.what());
    throw std::runtime_error((file ? config + " " + path : marker) + ": " + e.what());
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
