#pragma once
// Where the third-party data of ../shared lives, for tests that use it. Those
// tests skip (GTEST_SKIP) when the folder is absent, so the suite runs without it.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace vservo::test {

inline std::filesystem::path source_dir() { return VSERVO_SOURCE_DIR; }

/// ../shared/data next to the checkout (or $VSERVO_SHARED_DATA when set).
inline std::filesystem::path shared_data_dir()
{
  if (const char *env = std::getenv("VSERVO_SHARED_DATA"))
    return env;
  return source_dir().parent_path() / "shared" / "data";
}

}  // namespace vservo::test

/// Skips the current test with a reason when ../shared/data/<sub> does not exist.
#define VSERVO_REQUIRE_SHARED(sub)                                                                   \
  do {                                                                                               \
    const auto vservo_required_path = ::vservo::test::shared_data_dir() / (sub);                     \
    if (!std::filesystem::exists(vservo_required_path))                                              \
      GTEST_SKIP() << "third-party data not present: " << vservo_required_path.string();             \
  } while (false)
