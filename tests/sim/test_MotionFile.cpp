// SPDX-License-Identifier: GPL-2.0-or-later
// Motion files: parsing, precise errors, and a written motion read back exactly.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/core/NumberFormat.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/MotionGenerator.h>

namespace vservo {
namespace {

std::string error_of(const std::string &text)
{
  std::istringstream in(text);
  try {
    parse_motion(in, "motion.txt");
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

TEST(MotionFile, ParsesTabsSpacesCrlfTrailingBlanksAndBlankLines)
{
  std::istringstream in("-0.0315\t-0.819\t1.649\t0\t0\t-1.571\r\n\n  0.1 0.2 0.3 0.4 0.5 0.6   \r\n");
  const MarkerMotion motion = parse_motion(in, "dir/custom.txt");
  ASSERT_EQ(motion.poses.size(), 2u);
  EXPECT_EQ(motion.name, "custom");
  EXPECT_DOUBLE_EQ(motion.poses[0][1], -0.819);
  EXPECT_DOUBLE_EQ(motion.poses[1][5], 0.6);
  EXPECT_NEAR(motion.world_T_marker[1][0][3], 0.1, 1e-15);
}

TEST(MotionFile, ErrorsNameFileLineAndWhatWasExpected)
{
  EXPECT_EQ(error_of("0 0 0 0 0 0\n1 2 3 4 5\n"),
            "motion.txt:2: expected 6 columns 'X Y Z Roll Pitch Yaw', got 5: '1 2 3 4 5'");
  EXPECT_EQ(error_of("0 0 0 0 0 0 7\n"), "motion.txt:1: expected 6 columns 'X Y Z Roll Pitch Yaw', got 7: '0 0 0 0 0 0 7'");
  EXPECT_EQ(error_of("\n\n0 0 abc 0 0 0\n"), "motion.txt:3: column 3 (Z): expected a decimal number, got 'abc'");
  EXPECT_EQ(error_of("0 0 0 nan 0 0\n"), "motion.txt:1: column 4 (Roll): expected a decimal number, got 'nan'");
  EXPECT_EQ(error_of("0 0 0 0 inf 0\n"), "motion.txt:1: column 5 (Pitch): expected a decimal number, got 'inf'");
  EXPECT_EQ(error_of("0 0 0 0 0 1e999\n"), "motion.txt:1: column 6 (Yaw): '1e999' is too large (overflow: beyond 1.8e308)");
  EXPECT_EQ(error_of("0 0 0 0 0 1.5x\n"), "motion.txt:1: column 6 (Yaw): expected a decimal number, got '1.5x'");
  EXPECT_EQ(error_of(""), "motion.txt:1: empty file (expected lines 'X Y Z Roll Pitch Yaw')");
  EXPECT_EQ(error_of(" \r\n\t\n"), "motion.txt:2: no poses (expected lines 'X Y Z Roll Pitch Yaw')");
}

TEST(MotionFile, MissingFileIsNamed)
{
  try {
    load_motion_file("/nonexistent/motion.txt");
    FAIL() << "no error";
  } catch (const std::runtime_error &e) {
    EXPECT_STREQ(e.what(), "motion file /nonexistent/motion.txt: no such file");
  }
}

TEST(MotionFile, WriteThenReadIsExact)
{
  const std::vector<XyzRpy> poses = sample_motion({0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, project_motion_path(), 17);
  std::stringstream buffer;
  write_motion(buffer, poses);
  const MarkerMotion back = parse_motion(buffer, "roundtrip");
  ASSERT_EQ(back.poses.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k)
    for (int i = 0; i < 6; ++i)
      EXPECT_EQ(back.poses[k][i], std::abs(poses[k][i]) < kWrittenAsZero ? 0.0 : poses[k][i]);
}

}  // namespace
}  // namespace vservo
