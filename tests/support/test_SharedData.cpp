// SPDX-License-Identifier: GPL-2.0-or-later
// Where the tests find ../shared/data (tests/support/SharedData.h): $VSERVO_SHARED_DATA when
// set and not empty, and required only when $VSERVO_REQUIRE_SHARED_DATA is 1.

#include <filesystem>
#include <utility>

#include <gtest/gtest.h>

#include "support/ScopedVariable.h"
#include "support/SharedData.h"

namespace vservo {
namespace {

namespace fs = std::filesystem;

using test::ScopedVariable;

TEST(SharedData, AnEmptyVariableIsIgnoredAndAnyOtherNamesTheFolder)
{
  const fs::path next_to_checkout = test::source_dir().parent_path() / "shared" / "data";
  {
    const ScopedVariable empty("VSERVO_SHARED_DATA", "");
    EXPECT_EQ(test::shared_data_dir(), next_to_checkout);
  }
  const ScopedVariable elsewhere("VSERVO_SHARED_DATA", "/elsewhere/data");
  EXPECT_EQ(test::shared_data_dir(), fs::path("/elsewhere/data"));
}

TEST(SharedData, RequiredOnlyWhenTheVariableIsOne)
{
  for (const auto &[value, required] : {std::pair("1", true), std::pair("0", false), std::pair("", false),
                                        std::pair("yes", false)}) {
    const ScopedVariable variable("VSERVO_REQUIRE_SHARED_DATA", value);
    EXPECT_EQ(test::shared_data_required(), required) << "'" << value << "'";
  }
}

}  // namespace
}  // namespace vservo
