// SPDX-License-Identifier: GPL-2.0-or-later
// The window of `vservo servo --display` under a private Xvfb server: the camera twist of a dry
// run is drawn as an arrow from the image centre along (vx, vy), read back from the window
// (vpDisplay::getImage); without a twist the window shows the view as it is; and the dry run
// on a video opens it.

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "apps/ServoWindow.h"
#include "support/LiveTestSupport.h"
#include "support/ScopedVariable.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"

namespace vservo {
namespace {

using test::XvfbServer;

bool is_twist_colour(const vpRGBa &pixel)
{
  const vpColor &c = cli::ServoWindow::kTwistColour;
  return pixel.R == c.R && pixel.G == c.G && pixel.B == c.B;
}

bool frame_has_twist_colour(const cv::Mat &frame)
{
  const vpColor &c = cli::ServoWindow::kTwistColour;
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 0; x < frame.cols; ++x) {
      const cv::Vec3b p = frame.at<cv::Vec3b>(y, x);
      if (p[2] == c.R && p[1] == c.G && p[0] == c.B)
        return true;
    }
  return false;
}

TEST(ServoWindow, DrawsTheCameraTwistAsAnArrowFromTheImageCentre)
{
  if (!std::filesystem::exists(XvfbServer::kBinary))
    GTEST_SKIP() << "Xvfb (Debian package xvfb, which `make deps` installs) is missing: " << XvfbServer::kBinary;
  const XvfbServer xvfb;
  if (xvfb.display().empty())
    GTEST_SKIP() << "Xvfb is installed but did not start a display here: " << XvfbServer::kBinary;
  const test::ScopedVariable display("DISPLAY", xvfb.display().c_str());  // the window is opened in-process
  const cv::Mat frame = test::colour_marker_frames(1).front();
  ASSERT_FALSE(frame_has_twist_colour(frame)) << "the frame itself has the arrow's colour: the test sees nothing";

  // 0.12 m/s right and 0.05 m/s up: 120 px right, 50 px up of the centre (kArrowPxPerMetrePerSecond).
  vpColVector twist(6, 0.0);
  twist[0] = 0.12;
  twist[1] = -0.05;
  twist[5] = 0.3;
  cli::ServoWindow window;
  window.show(frame, twist);
  const vpImage<vpRGBa> shown = window.screenshot();
  ASSERT_EQ(shown.getWidth(), static_cast<unsigned>(frame.cols));
  ASSERT_EQ(shown.getHeight(), static_cast<unsigned>(frame.rows));
  const test::ScratchDirectory dir;
  test::write_screenshot(shown, dir / "vservo_servo_window.png");

  const double scale = cli::ServoWindow::kArrowPxPerMetrePerSecond;
  const cv::Point2d centre(frame.cols / 2.0, frame.rows / 2.0);
  const cv::Point2d tip = centre + cv::Point2d(scale * twist[0], scale * twist[1]);
  // Along the shaft, short of the head: the arrow's colour (3 px wide, so within a pixel of the line).
  for (const double along : {0.1, 0.3, 0.5, 0.7}) {
    const cv::Point2d p = centre + along * (tip - centre);
    bool hit = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        hit = hit || is_twist_colour(shown[cvRound(p.y) + dy][cvRound(p.x) + dx]);
    EXPECT_TRUE(hit) << "no arrow at " << along << " of the way, " << p;
  }
  // Beyond the tip, and the mirrored arrow, show the frame as it is.
  for (const cv::Point2d p : {centre + 1.3 * (tip - centre), centre - 0.5 * (tip - centre)}) {
    const cv::Point q(cvRound(p.x), cvRound(p.y));
    const vpRGBa pixel = shown[q.y][q.x];
    EXPECT_EQ(cv::Vec3b(pixel.B, pixel.G, pixel.R), frame.at<cv::Vec3b>(q)) << q;
  }
  // The numbers: text in the arrow's colour in the bottom-left corner.
  int text_pixels = 0;
  for (unsigned int y = shown.getHeight() - 60; y < shown.getHeight(); ++y)
    for (unsigned int x = 0; x < 400; ++x)
      text_pixels += is_twist_colour(shown[y][x]) ? 1 : 0;
  EXPECT_GT(text_pixels, 100);

  // Without a twist (a robot that moves): no arrow, no numbers.
  window.show(frame, std::nullopt);
  const vpImage<vpRGBa> plain = window.screenshot();
  int coloured = 0;
  for (unsigned int y = 0; y < plain.getHeight(); ++y)
    for (unsigned int x = 0; x < plain.getWidth(); ++x)
      coloured += is_twist_colour(plain[y][x]) ? 1 : 0;
  EXPECT_EQ(coloured, 0);
}

TEST(ServoWindow, DryRunOnAVideoShowsEveryFrame)
{
  if (!std::filesystem::exists(XvfbServer::kBinary))
    GTEST_SKIP() << "Xvfb (Debian package xvfb, which `make deps` installs) is missing: " << XvfbServer::kBinary;
  const XvfbServer xvfb;
  if (xvfb.display().empty())
    GTEST_SKIP() << "Xvfb is installed but did not start a display here: " << XvfbServer::kBinary;
  const test::ScratchDirectory dir("in"), out("out");
  const std::filesystem::path video = dir / "servo.avi";
  ASSERT_TRUE(test::write_video(video, test::colour_marker_frames(3), 3));
  const test::CommandResult run =
      test::run_vservo("servo --marker color --robot none --camera " + video.string() + " --display --out " +
                           out.path().string(),
                       "DISPLAY=" + xvfb.display());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(test::read_lines(out / "steps.csv").size(), 4u);  // the header and one row per frame
}

}  // namespace
}  // namespace vservo
