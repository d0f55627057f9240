// SPDX-License-Identifier: GPL-2.0-or-later
// The window of `--display` under a private Xvfb server: what it draws is read back from the
// window (vpDisplay::getImage) and the overlay's colours are where the points were detected;
// without a display the commands fail with one line.

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/LiveTestSupport.h"
#include "support/ScopedVariable.h"
#include "support/ScratchDirectory.h"
#include "support/SharedData.h"
#include "apps/DetectionWindow.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerPose.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/camera/CameraModel.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::XvfbServer;

bool is_colour(const vpRGBa &pixel, const vpColor &colour)
{
  return pixel.R == colour.R && pixel.G == colour.G && pixel.B == colour.B;
}

TEST(DetectionWindow, DrawsThePointsAndTheCentreOverTheFrame)
{
  const XvfbServer xvfb;
  ASSERT_TRUE(std::filesystem::exists(XvfbServer::kBinary))
      << "Xvfb (Debian package xvfb, a dependency `make deps` installs) is missing: " << XvfbServer::kBinary;
  if (xvfb.display().empty())
    GTEST_SKIP() << "Xvfb is installed but did not start a display here: " << XvfbServer::kBinary;
  const test::ScopedVariable display("DISPLAY", xvfb.display().c_str());  // the window is opened in-process
  const cv::Mat frame = test::colour_marker_frames(1).front();
  const MarkerDetection detection = make_detector("color")->detect(frame);
  ASSERT_TRUE(detection.found);
  const DetectionRecord record = to_detection_record("f.png", detection, 1.5);

  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const auto pose = marker_pose_from_detection(detection, artwork, Plate{cv::Size(kArtworkSizePx, kArtworkSizePx)},
                                               course_camera().parameters);
  ASSERT_TRUE(pose);

  cli::DetectionWindow window("vservo test");
  EXPECT_TRUE(window.show(frame, record, pose, course_camera().parameters));
  const vpImage<vpRGBa> shown = window.screenshot();
  ASSERT_EQ(shown.getWidth(), static_cast<unsigned>(frame.cols));
  ASSERT_EQ(shown.getHeight(), static_cast<unsigned>(frame.rows));
  const test::ScratchDirectory dir;
  test::write_screenshot(shown, dir / "vservo_detection_window.png");

  // The frame's own pixels there are the marker's red, blue and green: none is the overlay's colour.
  for (int k = 0; k < 4; ++k) {
    const cv::Point p(cvRound(record.points[k].x), cvRound(record.points[k].y));
    const cv::Vec3b original = frame.at<cv::Vec3b>(p);
    const vpColor colour = cli::DetectionWindow::kPointColour;
    EXPECT_FALSE(original[2] == colour.R && original[1] == colour.G && original[0] == colour.B);
    EXPECT_TRUE(is_colour(shown[p.y][p.x], colour)) << "p" << k + 1 << " at " << p;
  }
  const cv::Point c(cvRound(record.center.x), cvRound(record.center.y));
  EXPECT_TRUE(is_colour(shown[c.y][c.x], cli::DetectionWindow::kCentreColour)) << "c at " << c;
  // Far from the marker and the text the window shows the frame as it is.
  for (const cv::Point far : {cv::Point(1000, 300), cv::Point(40, 700), cv::Point(900, 740)}) {
    const cv::Vec3b original = frame.at<cv::Vec3b>(far);
    const vpRGBa pixel = shown[far.y][far.x];
    EXPECT_EQ(cv::Vec3b(pixel.B, pixel.G, pixel.R), original) << far;
  }
}

TEST(DetectionWindow, DetectCommandOpensItOnEveryFrame)
{
  const XvfbServer xvfb;
  ASSERT_TRUE(std::filesystem::exists(XvfbServer::kBinary))
      << "Xvfb (Debian package xvfb, a dependency `make deps` installs) is missing: " << XvfbServer::kBinary;
  if (xvfb.display().empty())
    GTEST_SKIP() << "Xvfb is installed but did not start a display here: " << XvfbServer::kBinary;
  const test::ScratchDirectory dir("frames"), out("out");
  const std::vector<cv::Mat> frames = test::colour_marker_frames(3);
  for (std::size_t k = 0; k < frames.size(); ++k)
    cv::imwrite((dir / ("f" + std::to_string(k) + ".png")).string(), frames[k]);
  const fs::path csv = out / "detections.csv";
  const test::CommandResult run = test::run_vservo(
      "detect --marker color --display --out " + csv.string() + " " + dir.path().string(), "DISPLAY=" + xvfb.display());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<DetectionRecord> records = load_detections(csv);
  ASSERT_EQ(records.size(), 3u);
  for (const DetectionRecord &r : records)
    EXPECT_EQ(r.status, DetectionStatus::found) << r.frame;
}

TEST(DetectionWindow, WithoutADisplayCommandsFailWithOneLine)
{
  const test::ScratchDirectory dir;
  cv::imwrite((dir / "f0.png").string(), test::colour_marker_frames(1).front());
  const std::string no_display = "env -u DISPLAY -u WAYLAND_DISPLAY";
  const test::CommandResult detect = test::run_vservo(
      "detect --marker color --display --out " + (dir / "d.csv").string() + " " + dir.path().string(), no_display);
  EXPECT_EQ(detect.exit_code, 1) << detect.output;
  EXPECT_EQ(std::count(detect.output.begin(), detect.output.end(), '\n'), 1) << detect.output;
  EXPECT_NE(detect.output.find("--display: no display"), std::string::npos) << detect.output;
  EXPECT_FALSE(fs::exists(dir / "d.csv"));

  const test::CommandResult servo =
      test::run_vservo("servo --marker color --motion " + (test::source_dir() / "data/motions/slow.txt").string() +
                           " --dt 0.1 --tau 0.003 --display --out " + (dir / "servo").string(),
                       no_display);
  EXPECT_EQ(servo.exit_code, 1) << servo.output;
  EXPECT_EQ(std::count(servo.output.begin(), servo.output.end(), '\n'), 1) << servo.output;
  EXPECT_NE(servo.output.find("--display: no display"), std::string::npos) << servo.output;

  // An unreachable X server: vpDisplayX's error, still one line.
  const test::CommandResult unreachable =
      test::run_vservo("detect --marker color --display --out " + (dir / "d.csv").string() + " " + dir.path().string(),
                       "env -u WAYLAND_DISPLAY DISPLAY=:65000");
  EXPECT_EQ(unreachable.exit_code, 1) << unreachable.output;
  EXPECT_EQ(std::count(unreachable.output.begin(), unreachable.output.end(), '\n'), 1) << unreachable.output;
  EXPECT_NE(unreachable.output.find("DISPLAY=:65000"), std::string::npos) << unreachable.output;
}

}  // namespace
}  // namespace vservo
