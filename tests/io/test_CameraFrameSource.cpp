// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo detect --camera`: a missing camera is one line naming it; a video file given as the
// camera goes through the camera's code and gives the rows detect writes for that video; the
// run stops at --frames K, and Ctrl-C (SIGINT) ends it with a complete CSV.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/LiveTestSupport.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/io/CsvCells.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

/// The row without its `ms` cell (the only one that differs between two runs).
std::vector<std::string> without_time(const std::string &row)
{
  std::vector<std::string> cells = csv::split_cells(row);
  if (cells.size() > 2)
    cells.erase(cells.begin() + 2);
  return cells;
}

/// A video of the colour marker, written once for the tests of this file (its folder lives as
/// long as the process).
const fs::path &marker_video()
{
  static const test::ScratchDirectory dir("video");
  static const fs::path video = [] {
    const fs::path path = dir / "clip.avi";
    return test::write_video(path, test::colour_marker_frames(6), 18) ? path : fs::path();
  }();
  return video;
}

TEST(CameraInput, AMissingCameraIsOneLineNamingIt)
{
  if (fs::exists("/dev/video7"))
    GTEST_SKIP() << "this machine has a camera 7";
  const test::ScratchDirectory dir("missing");
  const fs::path out = dir / "X.csv";
  const test::CommandResult run =
      test::run_vservo("detect --marker color --camera 7 --frames 10 --out " + out.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_NE(run.output.find("camera 7"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));

  const test::CommandResult device =
      test::run_vservo("detect --marker color --camera /dev/video7 --out " + out.string());
  EXPECT_EQ(device.exit_code, 1) << device.output;
  EXPECT_NE(device.output.find("camera /dev/video7"), std::string::npos) << device.output;
}

TEST(CameraInput, AVideoReadAsTheCameraGivesTheRowsOfDetectOnTheVideo)
{
  ASSERT_FALSE(marker_video().empty()) << "OpenCV cannot write MJPG/AVI here (libopencv-dev's videoio is required)";
  const test::ScratchDirectory dir("rows");
  const test::CommandResult files = test::run_vservo("detect --marker color --track --out " +
                                                     (dir / "files.csv").string() + " " + marker_video().string());
  ASSERT_EQ(files.exit_code, 0) << files.output;
  const test::CommandResult camera = test::run_vservo("detect --marker color --camera " + marker_video().string() +
                                                      " --out " + (dir / "camera.csv").string());
  ASSERT_EQ(camera.exit_code, 0) << camera.output;

  const std::vector<std::string> expected = test::read_lines(dir / "files.csv");
  const std::vector<std::string> got = test::read_lines(dir / "camera.csv");
  ASSERT_EQ(got.size(), 19u);  // header + 18 frames
  ASSERT_EQ(got.size(), expected.size());
  EXPECT_EQ(got[0], expected[0]);
  for (std::size_t k = 1; k < got.size(); ++k)
    EXPECT_EQ(without_time(got[k]), without_time(expected[k])) << "row " << k;
  for (const DetectionRecord &r : load_detections(dir / "camera.csv"))
    EXPECT_EQ(r.status, DetectionStatus::found) << r.frame;

  const test::CommandResult limited = test::run_vservo("detect --marker color --camera " + marker_video().string() +
                                                                " --frames 5 --out " + (dir / "five.csv").string());
  ASSERT_EQ(limited.exit_code, 0) << limited.output;
  const std::vector<std::string> five = test::read_lines(dir / "five.csv");
  ASSERT_EQ(five.size(), 6u);
  for (std::size_t k = 1; k < five.size(); ++k)
    EXPECT_EQ(without_time(five[k]), without_time(expected[k])) << "row " << k;
}

TEST(CameraInput, CtrlCEndsTheRunWithACompleteCsv)
{
  const test::ScratchDirectory dir("interrupt");
  const fs::path video = dir / "long.avi";
  const int total = 600;
  ASSERT_TRUE(test::write_video(video, test::colour_marker_frames(4), total))
      << "OpenCV cannot write MJPG/AVI here (libopencv-dev's videoio is required)";
  const fs::path out = dir / "c.csv";
  test::BackgroundVservo run({"detect", "--marker", "color", "--camera", video.string(), "--out", out.string()},
                             dir / "log.txt");
  ASSERT_GT(run.pid(), 0);
  // Rows are flushed as they come into the temporary file; SIGINT once a few are there.
  const fs::path partial = dir / (".c.live-" + std::to_string(run.pid()) + ".csv");
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (run.running() && test::read_lines(partial).size() < 4 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(run.running()) << "vservo ended before it could be interrupted: " << test::read_file(dir / "log.txt");
  ::kill(run.pid(), SIGINT);
  ASSERT_EQ(run.wait(), 0) << test::read_file(dir / "log.txt");

  const std::string log = test::read_file(dir / "log.txt");
  EXPECT_NE(log.find("stopped by Ctrl-C"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(partial));
  const std::string text = test::read_file(out);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const std::vector<DetectionRecord> records = load_detections(out);  // strict: throws on a cut row
  EXPECT_GE(records.size(), 3u);
  EXPECT_LT(records.size(), static_cast<std::size_t>(total));
  for (std::size_t k = 0; k < records.size(); ++k) {
    EXPECT_EQ(records[k].frame, "long.avi#" + std::to_string(k));
    EXPECT_EQ(records[k].status, DetectionStatus::found) << records[k].frame;
  }
  EXPECT_NE(log.find("detect: " + std::to_string(records.size()) + " frames"), std::string::npos) << log;
}

}  // namespace
}  // namespace vservo
