// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Each test's own scratch folder, named after the test, so tests run at once (ctest -j) never
// share a file; removed with the object unless the test failed, so what it wrote can be read.

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace vservo::test {

class ScratchDirectory {
public:
  /// <tmp>/vservo-<Suite>.<Test>/<name>, emptied and created: one object per name (no name: the
  /// test's whole folder, so not together with named ones), made in the test that uses it. <tmp>
  /// is std::filesystem::temp_directory_path() ($TMPDIR; ctest sets it to the build tree's tests/tmp).
  explicit ScratchDirectory(const std::string &name = "")
      : test_folder_(current_test_folder()), path_(test_folder_ / name)
  {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  /// Removes the folder, and the test's folder once nothing else is left in it; keeps both when
  /// the test has failed.
  ~ScratchDirectory()
  {
    if (::testing::Test::HasFailure())
      return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
    std::filesystem::remove(test_folder_, ignored);
  }
  ScratchDirectory(const ScratchDirectory &) = delete;
  ScratchDirectory &operator=(const ScratchDirectory &) = delete;

  const std::filesystem::path &path() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path &name) const { return path_ / name; }

private:
  static std::filesystem::path current_test_folder()
  {
    const ::testing::TestInfo *info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("vservo-") + info->test_suite_name() + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests: Prefix/Suite.Name/0
    return std::filesystem::temp_directory_path() / name;
  }

  std::filesystem::path test_folder_;
  std::filesystem::path path_;
};

}  // namespace vservo::test
