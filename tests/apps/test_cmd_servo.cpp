// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo servo --robot none`, the dry run: on a recorded video (`--camera FILE.avi`, the stand-in
// for a live camera) nothing moves, and steps.csv holds for every frame the camera twist that
// vpServo commands on that frame's detection (checked against a vpServo task built here on the
// same frames, detected again); the desired features come from the first frame or from a
// detections CSV (`--desired`); inputs that do not fit together are refused in one line.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include "support/LiveTestSupport.h"
#include "support/ScratchDirectory.h"
#include "support/SharedData.h"
#include "support/TestFiles.h"
#include <vservo/camera/CameraModel.h>
#include <vservo/eval/DetectionCsv.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/io/FrameSource.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 8;
constexpr double kDt = 0.04, kGain = 0.5, kZ = 0.5;
const char *const kTwistColumns[] = {"vx", "vy", "vz", "wx", "wy", "wz"};

double number_or_nan(const std::string &cell)
{
  char *end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  return !cell.empty() && *end == '\0' ? value : std::numeric_limits<double>::quiet_NaN();
}

// The numeric columns of a CSV by name (a cell that is no number, empty or text: not a number).
std::map<std::string, std::vector<double>> csv_columns(const fs::path &path)
{
  const std::vector<std::string> lines = test::read_lines(path);
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    std::stringstream row(lines[l]);
    std::string cell;
    for (std::size_t c = 0; std::getline(row, cell, ','); ++c) {
      if (l == 0)
        names.push_back(cell);
      else
        columns[names.at(c)].push_back(number_or_nan(cell));
    }
  }
  return columns;
}

// The frames of the video as vservo reads them, detected as the loop detects: from scratch,
// then tracking from the last frame where the marker was found.
std::vector<MarkerDetection> detections_of(const fs::path &video_path)
{
  cv::VideoCapture video;
  EXPECT_TRUE(open_video(video, video_path));
  const std::unique_ptr<MarkerDetector> detector = make_detector("color");
  std::vector<MarkerDetection> out;
  MarkerDetection previous;
  cv::Mat image;
  while (video.read(image)) {
    const MarkerDetection d = previous.found ? detector->track(image, previous) : detector->detect(image);
    out.push_back(d);
    previous = d.found ? d : MarkerDetection::not_found();
  }
  return out;
}

// p1..p4 as point features of the course camera (no distortion), at depth kZ.
std::vector<vpFeaturePoint> features_of(const std::vector<vpImagePoint> &pixels)
{
  const vpCameraParameters camera = course_camera().parameters;
  std::vector<vpFeaturePoint> features(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(camera, pixels[i], x, y);
    features[i].buildFrom(x, y, kZ);
  }
  return features;
}

// The classical IBVS law on one frame: vpServo, the camera's own twist, L at the current
// features, lambda = gain / dt.
vpColVector vpservo_twist(const std::vector<vpFeaturePoint> &current, const std::vector<vpFeaturePoint> &desired)
{
  std::vector<vpFeaturePoint> s = current, s_star = desired;
  vpServo task;
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  task.setLambda(kGain / kDt);
  for (std::size_t i = 0; i < s.size(); ++i)
    task.addFeature(s[i], s_star[i]);
  return task.computeControlLaw();
}

// Checks every row of `steps` against vpServo on the same frame's detection.
void expect_vpservo_twists(const fs::path &steps, const std::vector<MarkerDetection> &detections,
                           const std::vector<vpFeaturePoint> &desired)
{
  const std::map<std::string, std::vector<double>> columns = csv_columns(steps);
  const std::string header = test::first_line(steps);
  ASSERT_EQ(header.substr(header.size() - 18), ",vx,vy,vz,wx,wy,wz") << header;
  ASSERT_EQ(columns.at("vx").size(), detections.size());
  for (std::size_t k = 0; k < detections.size(); ++k) {
    ASSERT_TRUE(detections[k].found) << "frame " << k;
    EXPECT_EQ(columns.at("found")[k], 1) << "frame " << k;
    const vpColVector expected = vpservo_twist(features_of(detections[k].points), desired);
    for (unsigned int i = 0; i < 6; ++i)
      EXPECT_NEAR(columns.at(kTwistColumns[i])[k], expected[i], 1e-9) << "frame " << k << ", " << kTwistColumns[i];
  }
}

// The recorded video the dry run reads: renders of the colour marker moving across the image.
fs::path recorded_video(const test::ScratchDirectory &dir)
{
  const fs::path path = dir / "servo.avi";
  EXPECT_TRUE(test::write_video(path, test::colour_marker_frames(kFrames), kFrames));
  return path;
}

std::string dry_run(const fs::path &video, const fs::path &out)
{
  std::ostringstream command;
  command << "servo --marker color --robot none --camera " << video.string() << " --dt " << kDt << " --servo-gain "
          << kGain << " --out " << out.string();
  return command.str();
}

TEST(ServoDryRun, EveryFramesTwistIsVpServosOnItsDetection)
{
  const test::ScratchDirectory dir("in"), out("out");
  const fs::path video = recorded_video(dir);
  const test::CommandResult run = test::run_vservo(dry_run(video, out.path()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("max error not known (the images have no truth)"), std::string::npos) << run.output;

  const std::vector<MarkerDetection> detections = detections_of(video);
  ASSERT_EQ(detections.size(), static_cast<std::size_t>(kFrames));
  expect_vpservo_twists(out / "steps.csv", detections, features_of(detections.front().points));
  // The desired features are the first frame's: it commands nothing (but the rounding of its
  // features' way through 3-D and back), the marker's moves do.
  const std::map<std::string, std::vector<double>> columns = csv_columns(out / "steps.csv");
  for (const char *name : kTwistColumns)
    EXPECT_NEAR(columns.at(name).front(), 0, 1e-12) << name;
  EXPECT_GT(std::abs(columns.at("vx").back()), 1e-3);
}

TEST(ServoDryRun, DesiredFeaturesFromADetectionsCsv)
{
  const test::ScratchDirectory dir("in"), out("out");
  const fs::path video = recorded_video(dir);
  // The marker held where it should be: vservo detect on a view of its own.
  const fs::path held = dir / "held.png", desired_csv = dir / "desired.csv";
  cv::imwrite(held.string(), test::colour_marker_frames(kFrames + 2).back());
  const test::CommandResult detect =
      test::run_vservo("detect --marker color --out " + desired_csv.string() + " " + held.string());
  ASSERT_EQ(detect.exit_code, 0) << detect.output;
  const test::CommandResult run = test::run_vservo(dry_run(video, out.path()) + " --desired " + desired_csv.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const std::vector<DetectionRecord> records = load_detections(desired_csv);
  ASSERT_EQ(records.size(), 1u);
  ASSERT_EQ(records[0].status, DetectionStatus::found);
  std::vector<vpImagePoint> desired;
  for (const cv::Point2d &p : records[0].points)
    desired.emplace_back(p.y, p.x);
  expect_vpservo_twists(out / "steps.csv", detections_of(video), features_of(desired));
  // targets.csv holds those desired features.
  const std::map<std::string, std::vector<double>> targets = csv_columns(out / "targets.csv");
  ASSERT_EQ(targets.at("u_px").size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(targets.at("u_px")[i], records[0].points[i].x, 1e-6) << "p" << i + 1;
}

TEST(ServoDryRun, OnTheRenderedSceneTheCameraStaysWhileTheMarkerMoves)
{
  const test::ScratchDirectory out;
  const test::CommandResult run = test::run_vservo(
      "servo --marker color --robot none --motion " + (test::source_dir() / "data/motions/smooth_fast.txt").string() +
      " --dt 0.05 --out " + out.path().string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::map<std::string, std::vector<double>> steps = csv_columns(out / "steps.csv");
  const std::vector<double> &error = steps.at("err_max_px");
  // Nothing follows the marker: its true error grows with its motion (a moved camera holds it
  // within a few pixels on this motion), while a twist that would follow it is commanded.
  EXPECT_GT(*std::max_element(error.begin(), error.end()), 20.0);
  double largest_twist = 0;
  for (const char *name : kTwistColumns)
    for (const double v : steps.at(name))
      largest_twist = std::max(largest_twist, std::abs(v));
  EXPECT_GT(largest_twist, 0.01);
}

TEST(ServoDryRun, InputsThatDoNotFitAreOneLine)
{
  const test::ScratchDirectory dir("in"), out("out");
  const fs::path video = recorded_video(dir);
  const std::string camera = " --camera " + video.string() + " --out " + out.path().string();
  struct Case {
    std::string arguments;
    std::string message;
  };
  DetectionRecord lost;
  lost.frame = "away.png";
  lost.ms = 2.0;
  std::ostringstream no_found_row;
  no_found_row << detection_csv_header(false) << '\n';
  write_detection_row(no_found_row, lost);
  const fs::path none_found = test::write_file(dir / "none_found.csv", no_found_row.str());
  const fs::path short_row = test::write_file(dir / "short.csv", detection_csv_header(false) + "\nf.png,1,2,3,4\n");
  const std::vector<Case> cases{
      {"servo --marker color --robot none --out " + out.path().string(), "give --motion FILE or --camera N|PATH"},
      {"servo --marker color" + camera, "--camera needs --robot none"},
      {"servo --marker color --robot none --motion slow" + camera, "--motion or --camera, not both"},
      {"servo --marker color --robot none --tau 0.01" + camera, "--tau does not apply"},
      {"servo --marker color --robot none --desired " + (dir / "missing.csv").string() + camera, "missing.csv"},
      {"servo --marker color --robot none --desired " + none_found.string() + camera,
       none_found.string() + ": no row with found = 1"},
      {"servo --marker color --robot none --desired " + short_row.string() + camera,
       short_row.string() + ":2: expected 15 comma-separated cells"},
  };
  for (const Case &c : cases) {
    const test::CommandResult run = test::run_vservo(c.arguments);
    EXPECT_NE(run.exit_code, 0) << c.arguments;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.arguments << "\n" << run.output;
    EXPECT_FALSE(fs::exists(out / "steps.csv")) << c.arguments;
  }
}

}  // namespace
}  // namespace vservo
