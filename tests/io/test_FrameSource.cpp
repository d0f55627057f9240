// Frame input: directories in sorted order, videos frame by frame, and every unreadable frame
// reported by name; and vservo detect end to end on such inputs.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "support/RealSequence.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/io/FrameSource.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

cv::Mat test_image(int value) { return cv::Mat(48, 64, CV_8UC3, cv::Scalar(value, 255 - value, 40)); }

/// `dir` given good images, a zero-byte PNG, a truncated PNG, a truncated JPEG and a text file
/// with an image name; its path.
fs::path mixed_directory(const test::ScratchDirectory &dir)
{
  cv::imwrite((dir / "b_good.png").string(), test_image(10));
  cv::imwrite((dir / "a_good.png").string(), test_image(200));
  std::ofstream(dir / "c_empty.png");
  std::vector<uchar> png, jpg;
  cv::imencode(".png", test_image(90), png);
  cv::imencode(".jpg", test_image(90), jpg);
  std::ofstream(dir / "d_cut.png", std::ios::binary).write(reinterpret_cast<const char *>(png.data()), png.size() / 2);
  std::ofstream(dir / "e_cut.jpg", std::ios::binary).write(reinterpret_cast<const char *>(jpg.data()), jpg.size() - 40);
  std::ofstream(dir / "f_text.png") << "not an image";
  std::ofstream(dir / "notes.txt") << "ignored: not an image file name";
  return dir.path();
}

TEST(FrameSource, ReadsADirectoryInOrderAndReportsEveryBadFrame)
{
  const test::ScratchDirectory dir("frames");
  FrameSource source({mixed_directory(dir).string()});
  EXPECT_EQ(source.expected_count(), 6u);
  std::vector<Frame> frames;
  while (auto frame = source.next())
    frames.push_back(*frame);
  ASSERT_EQ(frames.size(), 6u);
  const std::vector<std::string> names{"a_good.png", "b_good.png", "c_empty.png", "d_cut.png", "e_cut.jpg", "f_text.png"};
  for (std::size_t k = 0; k < names.size(); ++k)
    EXPECT_EQ(frames[k].name, names[k]);
  EXPECT_FALSE(frames[0].image.empty());
  EXPECT_EQ(frames[0].image.at<cv::Vec3b>(0, 0)[0], 200);
  EXPECT_FALSE(frames[1].image.empty());
  for (std::size_t k = 2; k < frames.size(); ++k) {
    EXPECT_TRUE(frames[k].image.empty()) << frames[k].name;
    EXPECT_FALSE(frames[k].error.empty()) << frames[k].name;
  }
  EXPECT_NE(frames[2].error.find("0 bytes"), std::string::npos);
  EXPECT_NE(frames[3].error.find("truncated PNG"), std::string::npos);
  EXPECT_NE(frames[4].error.find("truncated JPEG"), std::string::npos);
}

TEST(FrameSource, MissingInputsAreErrors)
{
  EXPECT_THROW(FrameSource({"/nonexistent/frames"}), std::runtime_error);
  const test::ScratchDirectory empty("empty");
  EXPECT_THROW(FrameSource({empty.path().string()}), std::runtime_error);
}

TEST(FrameSource, VideoFramesAreNamedByIndex)
{
  const test::ScratchDirectory dir;
  const fs::path video = dir / "clip.avi";
  {
    // OpenCV's own MJPG/AVI writer is always built (the loop video needs it): not a reason to skip.
    cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48));
    ASSERT_TRUE(writer.isOpened()) << "OpenCV cannot write MJPG/AVI: " << video;
    for (int k = 0; k < 5; ++k)
      writer.write(test_image(40 * k));
  }
  FrameSource source({video.string()});
  std::vector<std::string> names;
  while (auto frame = source.next()) {
    EXPECT_FALSE(frame->image.empty()) << frame->name << ": " << frame->error;
    names.push_back(frame->name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"clip.avi#0", "clip.avi#1", "clip.avi#2", "clip.avi#3", "clip.avi#4"}));
}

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
