// SPDX-License-Identifier: GPL-2.0-or-later
// The undistorted columns of `vservo detect --camera-params`: written after the raw ones by
// ViSP's documented model, read by eval, refused for another image size.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/DistortedCameraFile.h"
#include "support/LiveTestSupport.h"
#include "support/ScratchDirectory.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/io/CsvCells.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::camera_file;
using test::expected_undistorted;

TEST(UndistortedPoints, DetectWritesThemAfterTheRawColumnsAndEvalReadsTheFile)
{
  const test::ScratchDirectory dir("frames"), out("out"), xml("xml");
  const std::vector<cv::Mat> frames = test::colour_marker_frames(2);
  for (std::size_t k = 0; k < frames.size(); ++k)
    cv::imwrite((dir / ("f" + std::to_string(k) + ".png")).string(), frames[k]);
  const fs::path csv = out / "d.csv";
  const test::CommandResult run =
      test::run_vservo("detect --marker color --camera-params " + camera_file(xml, "detect.xml").string() + " --out " +
                       csv.string() + " " + dir.path().string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, detection_csv_header(true));
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    const std::vector<std::string> cells = csv::split_cells(line);
    ASSERT_EQ(cells.size(), 25u) << line;
    EXPECT_EQ(cells[23], "1111") << line;
    ASSERT_EQ(cells[1], "1") << line;
    double largest_shift = 0;
    for (int k = 0; k < 5; ++k) {
      const cv::Point2d raw(std::stod(cells[3 + 2 * k]), std::stod(cells[4 + 2 * k]));
      const cv::Point2d undistorted(std::stod(cells[13 + 2 * k]), std::stod(cells[14 + 2 * k]));
      const cv::Point2d want = expected_undistorted(raw);
      // The raw cells are rounded to 1e-4 px before the model is applied here.
      EXPECT_NEAR(undistorted.x, want.x, 1e-3) << line;
      EXPECT_NEAR(undistorted.y, want.y, 1e-3) << line;
      largest_shift = std::max(largest_shift, cv::norm(undistorted - raw));
    }
    EXPECT_GT(largest_shift, 1.0) << "the distortion moves the corner points by pixels: " << line;
  }
  EXPECT_EQ(rows, 2);
  const std::vector<DetectionRecord> records = load_detections(csv);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].frame, "f0.png");

  // A calibration for another image size is refused, in one line.
  const test::CommandResult other =
      test::run_vservo("detect --marker color --camera-params " + camera_file(xml, "vga.xml", 640, 480).string() +
                       " --out " + csv.string() + " " + dir.path().string());
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_EQ(std::count(other.output.begin(), other.output.end(), '\n'), 1) << other.output;
  EXPECT_NE(other.output.find("640 x 480"), std::string::npos) << other.output;
}

}  // namespace
}  // namespace vservo
