// The detector factory: one detector for every marker kind, under its own name.

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/features/DetectorFactory.h>
#include <vservo/sim/MarkerTextures.h>

namespace vservo {
namespace {

TEST(DetectorFactory, EveryMarkerKindHasItsDetector)
{
  const std::vector<std::string> names = detector_names(), kinds = marker_kind_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), std::set<std::string>(kinds.begin(), kinds.end()));
  for (const std::string &name : names)
    EXPECT_EQ(make_detector(name)->name(), name);
}

}  // namespace
}  // namespace vservo
