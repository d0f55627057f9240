// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The shipped detector configs (data/config/*.yml) must spell out every parameter: a file that
// equals the defaults only because the loader fills in what is left out says nothing.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "support/SharedData.h"

namespace vservo::test {

/// The parameter names of a detector's parameter struct, read from the `visit("name", ...)`
/// lines of src/features/<params_module>.cpp (a detector folder and file, such as color/ColorMarkerParams): the one list the loader itself uses.
inline std::set<std::string> parameter_names(const std::string &params_module)
{
  const std::filesystem::path path = source_dir() / "src" / "features" / (params_module + ".cpp");
  std::ifstream in(path);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  // A plain search, not std::regex: GCC 12 warns (maybe-uninitialized) inside <regex> in the sanitizer build.
  std::set<std::string> names;
  const std::string opening = "visit(\"";
  for (std::size_t at = text.find(opening); at != std::string::npos; at = text.find(opening, at + 1)) {
    const std::size_t begin = at + opening.size(), end = text.find('"', begin);
    if (end != std::string::npos)
      names.insert(text.substr(begin, end - begin));
  }
  return names;
}

/// The top-level keys of a YAML parameter file.
inline std::set<std::string> yaml_keys(const std::filesystem::path &path)
{
  const cv::FileStorage storage(path.string(), cv::FileStorage::READ);
  std::set<std::string> keys;
  for (const cv::FileNode &node : storage.root())
    keys.insert(node.name());
  return keys;
}

/// Every parameter of `params_module` is a key of data/config/<config>.yml (and nothing else is).
inline void expect_every_parameter_in_shipped_config(const std::string &config, const std::string &params_module)
{
  const std::set<std::string> parameters = parameter_names(params_module);
  ASSERT_GE(parameters.size(), 5u) << "no visit(\"name\", ...) lines found in " << params_module << ".cpp";
  EXPECT_EQ(yaml_keys(source_dir() / "data" / "config" / (config + ".yml")), parameters) << config << ".yml";
}

}  // namespace vservo::test
