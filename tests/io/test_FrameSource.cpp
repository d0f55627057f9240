// SPDX-License-Identifier: GPL-2.0-or-later
// Frame input: directories in sorted order, videos frame by frame, and every unreadable frame
// reported by name.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "support/MixedFrameFolder.h"
#include "support/ScratchDirectory.h"
#include <vservo/io/FrameSource.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

using test::mixed_directory;
using test::test_image;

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

}  // namespace
}  // namespace vservo
