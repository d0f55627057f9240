#pragma once
// Each test's own scratch folder, named after the test, so tests run at once (ctest -j) never
// share a file.

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace vservo::test {

/// <tmp>/vservo-<Suite>.<Test>/<sub>, emptied and created: call it once per sub-folder, at the
/// start of the test. <tmp> is std::filesystem::temp_directory_path() ($TMPDIR; ctest sets it
/// to the build tree's tests/tmp).
inline std::filesystem::path scratch_dir(const std::string &sub = "")
{
  const ::testing::TestInfo *info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("vservo-") + info->test_suite_name() + "." + info->name();
  std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests: Prefix/Suite.Name/0
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name / sub;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace vservo::test
