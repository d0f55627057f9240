// The ground-truth CSV reader: the format of ../shared/data/real/ground_truth/README.md, strictly.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "SharedData.h"
#include "sim/GroundTruth.h"

namespace vservo {
namespace {

const std::string kRow =
    "f01.png,1,1,0.99621,1.69184763,-0.04317121427,567.9139688,0.02122126144,1.630187663,66.84501767,"
    "4.852021121e-05,-9.225137175e-05,1,774.690,273.817,685.512,185.683,860.435,186.986,864.277,362.344,687.658,"
    "361.976";

std::filesystem::path write_file(const std::string &name, const std::string &text)
{
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The message of the error load_ground_truth throws for `text`, or "" when it does not throw.
std::string error_for(const std::string &text)
{
  const auto path = write_file("vservo_gt_error.csv", text);
  try {
    load_ground_truth(path);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

TEST(GroundTruth, ReadsRowsWithCrlfBlanksAndEmptyGeometry)
{
  const std::string text = std::string(kGroundTruthHeader) + "\r\n" + kRow + "  \r\n" +
                           "f02.png,0,0,,,,,,,,,,,,,,,,,,,,\r\n\r\n";
  const auto frames = load_ground_truth(write_file("vservo_gt_ok.csv", text));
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
  const std::string text = std::string(kGroundTruthHeader) + "\n" + kRow + "\nf02.png,1,0,,,,,,,,,,,,,,,,,,,,\n";
  const auto frames = load_ground_truth(write_file("vservo_gt_in.csv", text));
  std::ostringstream out;
  write_ground_truth(out, frames);
  const auto again = load_ground_truth(write_file("vservo_gt_out.csv", out.str()));
  ASSERT_EQ(again.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(again[k].frame, frames[k].frame);
    EXPECT_EQ(again[k].visible, frames[k].visible);
    EXPECT_EQ(again[k].trusted, frames[k].trusted);
    ASSERT_EQ(again[k].geometry.has_value(), frames[k].geometry.has_value());
    if (!frames[k].geometry)
      continue;
    for (int i = 0; i < 9; ++i)
      EXPECT_NEAR(again[k].geometry->artwork_to_image(i / 3, i % 3), frames[k].geometry->artwork_to_image(i / 3, i % 3),
                  1e-9 * std::abs(frames[k].geometry->artwork_to_image(i / 3, i % 3)) + 1e-15);
    for (int p = 0; p < 4; ++p)
      EXPECT_NEAR(cv::norm(again[k].geometry->points[p] - frames[k].geometry->points[p]), 0.0, 1e-3);
  }
}

TEST(GroundTruth, ErrorsNameFileLineAndWhatWasExpected)
{
  const std::string header = std::string(kGroundTruthHeader) + "\n";
  const std::string file = (std::filesystem::temp_directory_path() / "vservo_gt_error.csv").string();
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
    const std::string message = error_for(c.text);
    EXPECT_NE(message.find(file + c.line), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
  EXPECT_THROW(load_ground_truth("/nonexistent/gt.csv"), std::runtime_error);
}

TEST(GroundTruth, ReadsTheRealSequencesFiles)
{
  VSERVO_REQUIRE_SHARED("real/ground_truth/marker_color.csv");
  const auto dir = test::shared_data_dir() / "real/ground_truth";
  const auto color = load_ground_truth(dir / "marker_color.csv");
  ASSERT_EQ(color.size(), 15u);
  EXPECT_EQ(color.front().frame, "marker_color_01.png");
  for (const auto &entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".csv") {
      EXPECT_NO_THROW(load_ground_truth(entry.path())) << entry.path();
    }
  }
}

}  // namespace
}  // namespace vservo
