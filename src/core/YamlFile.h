// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The flat YAML files of the project (detector parameters, synthetic sequence specs: one
// `key: value` or `key: [a, b]` per line), read with cv::FileStorage after a check of the text
// that OpenCV does not make: it reads "0x10" as 16, "010" as 8, "1e999" as inf and a repeated
// key silently, and its syntax errors name neither the file nor the line in plain words.

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace vservo {

/// A value of `key` that is not what it should be; YamlFile::where(key) places it in the file.
class YamlKeyError : public std::invalid_argument {
public:
  YamlKeyError(std::string key, const std::string &what) : std::invalid_argument(what), key_(std::move(key)) {}
  const std::string &key() const { return key_; }

private:
  std::string key_;
};

class YamlFile {
public:
  /// Reads and parses `path`; `what` names its role ("sequence spec"). The `%YAML:1.0` first
  /// line may be left out, a UTF-8 BOM is dropped. Every unquoted value that starts like a
  /// number must be a decimal number (features/DecimalNumber.h) without a leading zero; a key
  /// may appear once. Throws std::runtime_error "WHAT PATH:LINE: ..." otherwise.
  YamlFile(const std::filesystem::path &path, const std::string &what);

  /// The top-level map.
  cv::FileNode root() const { return storage_.root(); }

  /// "WHAT PATH:LINE" of the line that sets `key` ("WHAT PATH" when no line does).
  std::string where(const std::string &key) const;

  /// Throws std::runtime_error "WHERE(key): what".
  [[noreturn]] void fail(const std::string &key, const std::string &what) const;

private:
  void check_values(const std::string &text);

  std::string name_;  ///< "WHAT PATH"
  std::map<std::string, std::size_t> key_lines_;
  cv::FileStorage storage_;
};

}  // namespace vservo
