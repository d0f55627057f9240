// SPDX-License-Identifier: GPL-2.0-or-later
// The detections CSV: written rows read back, and errors naming the file and the line.

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

TEST(DetectionCsv, WrittenRowsReadBack)
{
  DetectionRecord found{"f.png", DetectionStatus::found, 0.25, {1.5, 2.5}, {}, "1101", ""};
  for (int k = 0; k < 4; ++k)
    found.points[k] = cv::Point2d(10.0 * k, 20.0 * k + 0.125);
  const DetectionRecord missing{"g.png", DetectionStatus::not_found, 0.5, {}, {}, "", "model-residual"};
  const DetectionRecord unreadable{"h.png", DetectionStatus::unreadable, std::nullopt, {}, {}, "", ""};
  std::ostringstream out;
  out << detection_csv_header(false) << '\n';
  for (const auto &r : {found, missing, unreadable})
    write_detection_row(out, r);
  EXPECT_NE(out.str().find("f.png,1,0.2500,1.5,2.5,0,0.125,"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find(",60.125,1101,\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("g.png,0,0.5000,,,,,,,,,,,,model-residual\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("h.png,unreadable,,,,,,,,,,,,,\n"), std::string::npos) << out.str();
  const test::ScratchDirectory dir;
  const auto back = load_detections(test::write_file(dir / "rt.csv", out.str()));
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].status, DetectionStatus::found);
  EXPECT_DOUBLE_EQ(back[0].points[3].y, 60.125);
  EXPECT_EQ(back[0].inside, "1101");
  EXPECT_EQ(back[1].status, DetectionStatus::not_found);
  EXPECT_EQ(back[1].reason, "model-residual");
  EXPECT_EQ(back[2].status, DetectionStatus::unreadable);
  EXPECT_FALSE(back[2].ms);
}

TEST(DetectionCsv, FilesWithoutTheInsideAndReasonColumnsStillRead)
{
  const test::ScratchDirectory dir;
  const auto back = load_detections(test::write_file(
      dir / "old.csv", detection_header() + "\na.png,1,1,1,2,3,4,5,6,7,8,9,10\nb.png,0,1,,,,,,,,,,\n"));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].inside, "1111");
  EXPECT_EQ(back[1].reason, "");
}

TEST(DetectionCsv, ErrorsNameFileAndLine)
{
  const test::ScratchDirectory dir;
  const fs::path path = dir / "bad.csv";
  const std::string header = detection_header() + "\n";
  const std::pair<std::string, std::string> cases[] = {
      {header + "a.png,yes,1,,,,,,,,,,\n", ":2: column 'found' must be 1, 0 or unreadable"},
      {header + "a.png,1,1,1,2,3\n", ":2: expected 13"},
      {header + "a.png,0,1,5,,,,,,,,,\n", ":2: column 'cx' must be empty"},
      {header + "a.png,1,1,1,2,3,4,5,6,7,8,x,11\n", ":2: column 'p4x': expected a decimal number"},
      {"frame,found\n", ":1: expected the header"},
      {detection_csv_header(false) + "\na.png,1,1,1,2,3,4,5,6,7,8,9,10,11x1,\n", ":2: column 'inside' of a found row"},
      {detection_csv_header(false) + "\na.png,1,1,1,2,3,4,5,6,7,8,9,10,1111,why\n", ":2: column 'reason' must be empty"},
      {detection_csv_header(false) + "\na.png,0,1,,,,,,,,,,,1111,\n", ":2: column 'inside' must be empty"},
  };
  for (const auto &[text, expected] : cases) {
    test::write_file(path, text);
    try {
      load_detections(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find(path.string() + expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vservo
