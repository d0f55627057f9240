// SPDX-License-Identifier: GPL-2.0-or-later
// The detector factory: one detector for every marker kind, under its own name.

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerKind.h>

namespace vservo {
namespace {

TEST(DetectorFactory, EveryMarkerKindHasItsDetector)
{
  for (const std::string &name : marker_kind_names())
    EXPECT_EQ(make_detector(name)->name(), name);
  EXPECT_THROW(make_detector("marker4"), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
