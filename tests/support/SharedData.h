// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Where the third-party data of ../shared lives, for tests that use it. When the folder is
// absent those tests skip (GTEST_SKIP), so the suite runs without it; with
// VSERVO_REQUIRE_SHARED_DATA=1 (CI, where it is always there) they fail instead. When the
// folder is there, anything missing in it is a failure.

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace vservo::test {

inline std::filesystem::path source_dir() { return VSERVO_SOURCE_DIR; }

/// ../shared/data next to the checkout, or $VSERVO_SHARED_DATA when set and not empty.
inline std::filesystem::path shared_data_dir()
{
  const char *env = std::getenv("VSERVO_SHARED_DATA");
  if (env && *env)
    return env;
  return source_dir().parent_path() / "shared" / "data";
}

/// True when $VSERVO_REQUIRE_SHARED_DATA is 1: a missing ../shared/data is then an error.
inline bool shared_data_required()
{
  const char *env = std::getenv("VSERVO_REQUIRE_SHARED_DATA");
  return env && std::strcmp(env, "1") == 0;
}

}  // namespace vservo::test

/// Skips the current test with a reason when ../shared/data is absent (fails when it is
/// required), and fails naming the path when ../shared/data is there but <sub> is not.
#define VSERVO_REQUIRE_SHARED(sub)                                                                   \
  do {                                                                                               \
    const auto vservo_shared_root = ::vservo::test::shared_data_dir();                               \
    if (!std::filesystem::is_directory(vservo_shared_root)) {                                        \
      if (::vservo::test::shared_data_required())                                                    \
        GTEST_FAIL() << "VSERVO_REQUIRE_SHARED_DATA=1 but the third-party data is not present: "     \
                     << vservo_shared_root.string();                                                 \
      GTEST_SKIP() << "third-party data not present: " << vservo_shared_root.string();               \
    }                                                                                                \
    const auto vservo_required_path = vservo_shared_root / (sub);                                    \
    if (!std::filesystem::exists(vservo_required_path))                                              \
      GTEST_FAIL() << vservo_shared_root.string() << " is there but " << vservo_required_path.string() \
                   << " is missing";                                                                 \
  } while (false)
