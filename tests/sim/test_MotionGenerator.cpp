// SPDX-License-Identifier: GPL-2.0-or-later
// The project's generated motions: from the start pose to the path's end, the committed files
// its output, their speeds comparable to the course's motions.

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/SharedData.h"
#include <vservo/core/NumberFormat.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/MotionGenerator.h>
#include <vservo/sim/Scene.h>

namespace vservo {
namespace {

TEST(MotionGenerator, StartsAtTheStartPoseAndEndsAtThePathsEnd)
{
  const XyzRpy start = xyz_rpy_from_pose(marker_start_pose());
  const std::vector<MotionSegment> path = project_motion_path();
  const std::vector<XyzRpy> poses = sample_motion(start, path, 49);
  ASSERT_EQ(poses.size(), 49u);
  XyzRpy end = start;
  for (const MotionSegment &segment : path)
    for (int i = 0; i < 6; ++i)
      end[i] += segment.delta[i];
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(poses.front()[i], start[i]);
    EXPECT_NEAR(poses.back()[i], end[i], 1e-12);
  }
}

TEST(MotionGenerator, CommittedMotionFilesAreTheGeneratorsOutput)
{
  const XyzRpy start = xyz_rpy_from_pose(marker_start_pose());
  const std::pair<const char *, std::size_t> files[] = {{"slow", 500}, {"medium", 166}, {"fast", 49}};
  for (const auto &[name, count] : files) {
    const MarkerMotion committed =
        load_motion_file(test::source_dir() / "data" / "motions" / (std::string(name) + ".txt"));
    const std::vector<XyzRpy> generated = sample_motion(start, project_motion_path(), static_cast<int>(count));
    ASSERT_EQ(committed.poses.size(), count) << name;
    for (std::size_t k = 0; k < count; ++k)
      for (int i = 0; i < 6; ++i)
        ASSERT_EQ(committed.poses[k][i], std::abs(generated[k][i]) < kWrittenAsZero ? 0.0 : generated[k][i])
            << name << " pose " << k;
  }
}

TEST(MotionGenerator, SpeedsAreComparableToTheCourseMotions)
{
  VSERVO_REQUIRE_SHARED("motions/MarkerMotionFast.txt");
  // Largest per-pose translation of the fast motions, ours vs the course's.
  const auto max_step = [](const MarkerMotion &m) {
    double worst = 0;
    for (std::size_t k = 1; k < m.poses.size(); ++k)
      worst = std::max(worst, std::hypot(m.poses[k][0] - m.poses[k - 1][0], m.poses[k][1] - m.poses[k - 1][1],
                                         m.poses[k][2] - m.poses[k - 1][2]));
    return worst;
  };
  const double course = max_step(load_motion_file(test::shared_data_dir() / "motions" / "MarkerMotionFast.txt"));
  const double ours = max_step(load_motion_file(test::source_dir() / "data" / "motions" / "fast.txt"));
  EXPECT_GT(ours, 0.5 * course);
  EXPECT_LT(ours, 2.0 * course);
}

}  // namespace
}  // namespace vservo
