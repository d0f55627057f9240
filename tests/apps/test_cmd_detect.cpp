// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo detect` end to end: unreadable frames recorded and named, real frames with tracking
// and annotation, and bad command lines in one line.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/MixedFrameFolder.h"
#include "support/RealSequence.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::mixed_directory;

int run(const std::string &arguments, const fs::path &log)
{
  const std::string command = std::string(VSERVO_VSERVO_BINARY) + " " + arguments + " > " + log.string() + " 2>&1";
  return std::system(command.c_str());
}

TEST(DetectCommand, RecordsUnreadableFramesAndNamesThem)
{
  const test::ScratchDirectory frames("frames"), out("out");
  const fs::path dir = mixed_directory(frames);
  ASSERT_EQ(run("detect --marker color --out " + (out / "d.csv").string() + " " + dir.string(), out / "log.txt"), 0)
      << test::read_file(out / "log.txt");
  const auto records = load_detections(out / "d.csv");
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[0].status, DetectionStatus::not_found);
  EXPECT_TRUE(records[0].ms);
  for (std::size_t k = 2; k < 6; ++k)
    EXPECT_EQ(records[k].status, DetectionStatus::unreadable) << records[k].frame;
  const std::string log = test::read_file(out / "log.txt");
  EXPECT_NE(log.find("unreadable frame d_cut.png"), std::string::npos) << log;
  EXPECT_NE(log.find("6 frames, 0 found, 2 not found, 4 unreadable"), std::string::npos) << log;
}

// "-": INPUT names read from standard input, the CSV written to standard output, the same rows
// (but the times) as the files read and written by name.
TEST(DetectCommand, ReadsItsInputListFromStandardInputAndWritesTheCsvToStandardOutput)
{
  const test::ScratchDirectory frames("frames"), out("out");
  const fs::path dir = mixed_directory(frames);
  ASSERT_EQ(run("detect --marker color --out " + (out / "named.csv").string() + " " + dir.string(), out / "log.txt"), 0)
      << test::read_file(out / "log.txt");
  const auto named = load_detections(out / "named.csv");
  std::string list;
  for (const DetectionRecord &record : named)
    list += (dir / record.frame).string() + "\n";
  test::write_file(out / "list.txt", list);
  const std::string command = std::string(VSERVO_VSERVO_BINARY) + " detect --marker color --out - - < " +
                              (out / "list.txt").string() + " > " + (out / "stdout.csv").string() + " 2> " +
                              (out / "stderr.txt").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << test::read_file(out / "stderr.txt");
  EXPECT_NE(test::read_file(out / "stderr.txt").find("wrote standard output"), std::string::npos);
  const auto piped = load_detections(out / "stdout.csv");
  ASSERT_EQ(piped.size(), named.size());
  for (std::size_t k = 0; k < named.size(); ++k) {
    EXPECT_EQ(piped[k].frame, named[k].frame);
    EXPECT_EQ(piped[k].status, named[k].status) << named[k].frame;
  }
  EXPECT_FALSE(fs::exists("-"));
}

TEST(DetectCommand, RealFramesWithTrackingAndAnnotation)
{
  VSERVO_REQUIRE_SHARED("real/marker_color");
  const std::vector<GroundTruthFrame> truth = test::real_ground_truth("marker_color");
  const std::vector<std::string> names{"marker_color_01.png", "marker_color_03.png"};
  std::string inputs;
  for (const std::string &name : names) {
    ASSERT_TRUE(test::ground_truth_row(truth, "marker_color", name).trusted) << name;
    test::read_real_frame("marker_color", name);
    inputs += " " + (test::real_data_dir() / "marker_color" / name).string();
  }
  const test::ScratchDirectory out;
  ASSERT_EQ(run("detect --marker color --out " + (out / "full.csv").string() + inputs, out / "log1.txt"), 0);
  ASSERT_EQ(run("detect --marker color --track --annotate " + (out / "img").string() + " --out " +
                    (out / "track.csv").string() + inputs,
                out / "log2.txt"),
            0);
  const auto full = load_detections(out / "full.csv"), tracked = load_detections(out / "track.csv");
  ASSERT_EQ(full.size(), names.size());
  ASSERT_EQ(tracked.size(), names.size());
  for (std::size_t f = 0; f < names.size(); ++f) {
    EXPECT_EQ(full[f].frame, names[f]);
    ASSERT_EQ(full[f].status, DetectionStatus::found);
    ASSERT_EQ(tracked[f].status, DetectionStatus::found);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(cv::norm(full[f].points[k] - tracked[f].points[k]), 0.0, 1e-4) << "4 decimals in the CSV";
    EXPECT_TRUE(fs::exists(out / "img" / names[f])) << names[f];
  }
}

TEST(DetectCommand, BadCommandLinesFailWithOneLine)
{
  const test::ScratchDirectory out;
  const std::pair<std::string, std::string> cases[] = {
      // lists the valid markers
      {"detect --marker nosuch --out " + (out / "d.csv").string() + " " + out.path().string(), "color"},
      {"detect --marker color --out " + (out / "d.csv").string() + " /nonexistent.png", "/nonexistent.png"},
  };
  for (const auto &[arguments, expected] : cases) {
    EXPECT_NE(run(arguments, out / "log.txt"), 0) << arguments;
    const std::string log = test::read_file(out / "log.txt");
    EXPECT_NE(log.find(expected), std::string::npos) << arguments << " printed: " << log;
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << arguments << " printed: " << log;
  }
  EXPECT_FALSE(fs::exists(out / "d.csv")) << "no output file for a failed run";
}

}  // namespace
}  // namespace vservo
