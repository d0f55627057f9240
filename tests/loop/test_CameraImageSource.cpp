// SPDX-License-Identifier: GPL-2.0-or-later
// A video file through the camera image source (`vservo servo --camera PATH`): its frames in
// order whatever the robot's pose, no truth, its frame period from its frame rate, the end of
// the video as the end of the run, and a frame of another size than the calibration's refused.

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/LiveTestSupport.h"
#include "support/ScratchDirectory.h"
#include <vservo/camera/CameraModel.h>
#include <vservo/loop/CameraImageSource.h>

namespace vservo {
namespace {

TEST(CameraImageSource, AVideosFramesInOrderUntilItEnds)
{
  const test::ScratchDirectory dir;
  const std::vector<cv::Mat> frames = test::colour_marker_frames(2);
  ASSERT_TRUE(test::write_video(dir / "clip.avi", frames, 3));  // 25 frames per second
  CameraImageSource source((dir / "clip.avi").string(), course_camera().image_size);
  EXPECT_EQ(source.name(), (dir / "clip.avi").string());
  ASSERT_TRUE(source.frame_period());
  EXPECT_NEAR(*source.frame_period(), 1.0 / 25, 1e-9);
  vpHomogeneousMatrix moved;
  moved.buildFrom(0.3, 0, 0, 0, 0.5, 0);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::optional<Acquisition> a = source.acquire(k, k == 1 ? moved : vpHomogeneousMatrix());
    ASSERT_TRUE(a) << "frame " << k;
    EXPECT_FALSE(a->truth);
    EXPECT_FALSE(a->measured);
    ASSERT_EQ(a->image.size(), frames[0].size());
    // Motion-JPEG: close to the frame written, and closer to it than to the other one.
    const cv::Mat &written = frames[k % 2], &other = frames[(k + 1) % 2];
    EXPECT_LT(cv::norm(a->image, written, cv::NORM_L1), cv::norm(a->image, other, cv::NORM_L1)) << "frame " << k;
  }
  EXPECT_FALSE(source.acquire(3, vpHomogeneousMatrix()));
}

TEST(CameraImageSource, AFrameOfAnotherSizeThanTheCalibrationsIsRefused)
{
  const test::ScratchDirectory dir;
  ASSERT_TRUE(test::write_video(dir / "clip.avi", test::colour_marker_frames(1), 1));
  CameraImageSource source((dir / "clip.avi").string(), cv::Size(640, 480));
  try {
    source.acquire(0, vpHomogeneousMatrix());
    ADD_FAILURE() << "a 1024 x 768 frame taken for a 640 x 480 camera";
  } catch (const std::runtime_error &e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("clip.avi#0 is 1024 x 768 px, the camera's calibration 640 x 480 px"), std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace vservo
