// SPDX-License-Identifier: GPL-2.0-or-later
// The ground-truth CSV reader: the format of ../shared/data/real/ground_truth/README.md, strictly.

#include <filesystem>
#include <algorithm>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/RealSequence.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/io/GroundTruth.h>

namespace vservo {
namespace {

const std::string kRow =
    "f01.png,1,1,0.99621,1.69184763,-0.04317121427,567.9139688,0.02122126144,1.630187663,66.84501767,"
    "4.852021121e-05,-9.225137175e-05,1,774.690,273.817,685.512,185.683,860.435,186.986,864.277,362.344,687.658,"
    "361.976";

/// The message of the error load_ground_truth throws for `text` written to `path`, or "" when it does not throw.
std::string error_for(const std::filesystem::path &path, const std::string &text)
{
  test::write_file(path, text);
  try {
    load_ground_truth(path);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

TEST(GroundTruth, ReadsRowsWithCrlfBlanksAndEmptyGeometry)
{
  const std::string text = ground_truth_header() + "\r\n" + kRow + "  \r\n" +
                           "f02.png,0,0,,,,,,,,,,,,,,,,,,,,\r\n\r\n";
  const test::ScratchDirectory dir;
  const auto frames = load_ground_truth(test::write_file(dir / "ok.csv", text));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].frame, "f01.png");
  EXPECT_TRUE(frames[0].visible && frames[0].trusted);
  ASSERT_TRUE(frames[0].ecc);
  EXPECT_DOUBLE_EQ(*frames[0].ecc, 0.99621);
  ASSERT_TRUE(frames[0].geometry);
  EXPECT_DOUBLE_EQ(frames[0].geometry->artwork_to_image(0, 2), 567.9139688);
  EXPECT_DOUBLE_EQ(frames[0].geometry->center.y, 273.817);
  EXPECT_DOUBLE_EQ(frames[0].geometry->points[3].x, 687.658);
  EXPECT_FALSE(frames[1].visible);
  EXPECT_FALSE(frames[1].ecc);
  EXPECT_FALSE(frames[1].geometry) << "empty geometry cells mean 'not established'";
}

TEST(GroundTruth, WriteThenReadGivesTheSameRows)
{
  // Rows with ecc and geometry, neither, and ecc alone.
  const std::string text = ground_truth_header() + "\n" + kRow + "\nf02.png,1,0,,,,,,,,,,,,,,,,,,,,\n" +
                           "f03.png,0,0,0.875" + std::string(19, ',') + "\n";
  const test::ScratchDirectory dir;
  const auto frames = load_ground_truth(test::write_file(dir / "in.csv", text));
  std::ostringstream out;
  write_ground_truth(out, frames);
  const auto again = load_ground_truth(test::write_file(dir / "out.csv", out.str()));
  ASSERT_EQ(frames.size(), 3u);
  ASSERT_EQ(again.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(again[k].frame, frames[k].frame);
    EXPECT_EQ(again[k].visible, frames[k].visible);
    EXPECT_EQ(again[k].trusted, frames[k].trusted);
    ASSERT_EQ(again[k].ecc.has_value(), frames[k].ecc.has_value());
    if (frames[k].ecc) {
      EXPECT_NEAR(*again[k].ecc, *frames[k].ecc, 1e-9);
    }
    ASSERT_EQ(again[k].geometry.has_value(), frames[k].geometry.has_value());
    if (!frames[k].geometry)
      continue;
    EXPECT_NEAR(cv::norm(again[k].geometry->center - frames[k].geometry->center), 0.0, 1e-3);
    for (int i = 0; i < 9; ++i)
      EXPECT_NEAR(again[k].geometry->artwork_to_image(i / 3, i % 3), frames[k].geometry->artwork_to_image(i / 3, i % 3),
                  1e-9 * std::abs(frames[k].geometry->artwork_to_image(i / 3, i % 3)) + 1e-15);
    for (int p = 0; p < 4; ++p)
      EXPECT_NEAR(cv::norm(again[k].geometry->points[p] - frames[k].geometry->points[p]), 0.0, 1e-3);
  }
}

TEST(GroundTruth, ErrorsNameFileLineAndWhatWasExpected)
{
  const std::string header = ground_truth_header() + "\n";
  const test::ScratchDirectory dir;
  const std::string file = (dir / "error.csv").string();
  struct Case {
    std::string text, line, expected;
  };
  const Case cases[] = {
      {"frame,visible\n" + kRow + "\n", ":1:", "header"},
      {header + kRow + "\nf02.png,1,1\n", ":3:", "23 comma-separated cells"},
      {header + "f02.png,2,0,,,,,,,,,,,,,,,,,,,,\n", ":2:", "'visible' must be 0 or 1"},
      {header + "f02.png,1,0,high,,,,,,,,,,,,,,,,,,,\n", ":2:", "column 'ecc': expected a decimal number"},
      {header + "f02.png,1,0,,1,0,0,0,1,0,0,0,1,,,,,,,,,,\n", ":2:", "all filled or all empty"},
      {header + "f02.png,1,1,,,,,,,,,,,,,,,,,,,,\n", ":2:", "trusted=1 requires"},
      {header + kRow + "\n" + kRow + "\n", ":3:", "appears twice"},
      {header + ",1,0,,,,,,,,,,,,,,,,,,,,\n", ":2:", "'frame' is empty"},
      {"", ":1:", "empty file"},
  };
  for (const Case &c : cases) {
    const std::string message = error_for(file, c.text);
    EXPECT_NE(message.find(file + c.line), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
  EXPECT_THROW(load_ground_truth("/nonexistent/gt.csv"), std::runtime_error);
}

/// Every sequence's ground truth against its frame folder (the same frames, rows in the file)
/// and the counts of the course data as curated; no other CSV in the folder.
TEST(GroundTruth, ReadsTheRealSequencesFiles)
{
  VSERVO_REQUIRE_SHARED("real/ground_truth");
  std::set<std::string> expected, present;
  for (const test::RealSequenceCounts &counts : test::kRealSequences) {
    SCOPED_TRACE(counts.sequence);
    expected.insert(std::string(counts.sequence) + ".csv");
    const std::vector<GroundTruthFrame> rows = test::real_ground_truth(counts.sequence);
    EXPECT_EQ(rows.size(), counts.frames);
    EXPECT_EQ(std::count_if(rows.begin(), rows.end(), [](const GroundTruthFrame &r) { return r.trusted; }),
              static_cast<long>(counts.trusted));
    EXPECT_EQ(rows.front().frame, std::string(counts.sequence) + "_01.png");
  }
  for (const auto &entry : std::filesystem::directory_iterator(test::real_data_dir() / "ground_truth"))
    if (entry.path().extension() == ".csv")
      present.insert(entry.path().filename().string());
  EXPECT_EQ(present, expected);
}

}  // namespace
}  // namespace vservo
