// SPDX-License-Identifier: GPL-2.0-or-later
// The simulated camera of `vservo servo` and `vservo track --camera-params`: its targets and
// errors follow the file's intrinsics, and a file it cannot use is refused in one line.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include <vservo/io/CsvCells.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/sim/MotionFile.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

// A distortion-free camera unlike the course's: another focal length, an off-centre principal
// point and another image size.
constexpr double kPx = 600, kPy = 600, kU0 = 410, kV0 = 290;
constexpr int kWidth = 800, kHeight = 600;

fs::path pinhole_camera_file(const test::ScratchDirectory &dir, const std::string &name, bool with_size = true)
{
  const fs::path path = dir / name;
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<root>\n  <camera>\n    <name>sim</name>\n";
  if (with_size)
    out << "    <image_width>" << kWidth << "</image_width>\n    <image_height>" << kHeight << "</image_height>\n";
  out << "    <model>\n      <type>perspectiveProjWithoutDistortion</type>\n      <px>" << kPx << "</px>\n      <py>"
      << kPy << "</py>\n      <u0>" << kU0 << "</u0>\n      <v0>" << kV0 << "</v0>\n    </model>\n  </camera>\n</root>\n";
  return path;
}

// The first three poses of the project's fast motion, in `dir`: enough for the first frame's targets.
fs::path short_motion(const test::ScratchDirectory &dir)
{
  const fs::path path = dir / "short.txt";
  std::ifstream in(std::string(VSERVO_SOURCE_DIR) + "/data/motions/fast.txt");
  std::ofstream out(path);
  std::string line;
  for (int k = 0; k < 3 && std::getline(in, line); ++k)
    out << line << '\n';
  return path;
}

// The pinhole projection written out: u = u0 + px X / Z, v = v0 + py Y / Z, of a point given
// in the marker frame, seen from the PA10's start camera with the marker at the first pose of `motion`.
cv::Point2d projected(double px, double py, double u0, double v0, const vpColVector &in_marker, const fs::path &motion)
{
  const vpHomogeneousMatrix camera_T_marker = world_T_camera(make_pa10_model(), pa10_start_configuration()).inverse() *
                                              load_motion_file(motion).world_T_marker.front();
  const vpColVector p = camera_T_marker * vpColVector({in_marker[0], in_marker[1], in_marker[2], 1.0});
  return {u0 + px * p[0] / p[2], v0 + py * p[1] / p[2]};
}

std::vector<std::vector<std::string>> csv_rows(const fs::path &path)
{
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);)
    rows.push_back(csv::split_cells(line));
  return rows;
}

// targets.csv's rows: name -> (u, v) desired and exact.
struct TargetRow {
  std::string name;
  cv::Point2d desired, exact;
};

std::vector<TargetRow> targets_of(const test::ScratchDirectory &dir)
{
  const auto rows = csv_rows(dir / "targets.csv");
  EXPECT_FALSE(rows.empty());
  EXPECT_EQ(rows.at(0), (std::vector<std::string>{"point", "u_px", "v_px", "exact_u_px", "exact_v_px"}));
  std::vector<TargetRow> out;
  for (std::size_t r = 1; r < rows.size(); ++r)
    out.push_back({rows[r].at(0), {std::stod(rows[r].at(1)), std::stod(rows[r].at(2))},
                   {std::stod(rows[r].at(3)), std::stod(rows[r].at(4))}});
  return out;
}

TEST(SimulatedCamera, ServoTargetsAreTheFilesProjections)
{
  const test::ScratchDirectory inputs("inputs"), with_file("camera_file"), course("course");
  const fs::path motion = short_motion(inputs);
  const std::string common = "servo --marker color --motion " + motion.string() + " --dt 0.05 --tau 0.02 --out ";
  const test::CommandResult run =
      test::run_vservo(common + with_file.path().string() + " --camera-params " +
                       pinhole_camera_file(inputs, "servo.xml").string() + " --camera-name sim");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const test::CommandResult default_run = test::run_vservo(common + course.path().string());
  ASSERT_EQ(default_run.exit_code, 0) << default_run.output;

  // The servoed points on the plate (metres, marker frame), as the command reports them.
  const auto plate = csv_rows(with_file / "servo_points.csv");
  const std::vector<TargetRow> targets = targets_of(with_file), course_targets = targets_of(course);
  ASSERT_EQ(targets.size(), 4u);
  ASSERT_EQ(plate.size(), 5u);
  ASSERT_EQ(course_targets.size(), 4u);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    SCOPED_TRACE(targets[i].name);
    ASSERT_EQ(plate[i + 1].at(0), targets[i].name);
    const vpColVector point({std::stod(plate[i + 1][1]), std::stod(plate[i + 1][2]), std::stod(plate[i + 1][3])});
    const cv::Point2d want = projected(kPx, kPy, kU0, kV0, point, motion);
    EXPECT_NEAR(targets[i].exact.x, want.x, 1e-6);
    EXPECT_NEAR(targets[i].exact.y, want.y, 1e-6);
    // The desired features are the first frame's detections of the view rendered by that camera.
    EXPECT_LT(cv::norm(targets[i].desired - want), 0.5);
    const cv::Point2d course_want = projected(823, 823, 512, 384, point, motion);
    EXPECT_NEAR(course_targets[i].exact.x, course_want.x, 1e-6);
    EXPECT_NEAR(course_targets[i].exact.y, course_want.y, 1e-6);
    EXPECT_LT(cv::norm(course_targets[i].desired - course_want), 0.5);
    EXPECT_GT(cv::norm(targets[i].desired - course_targets[i].desired), 20.0) << "the file's camera changes nothing";
  }
}

TEST(SimulatedCamera, TrackTargetsAndErrorsFollowTheFilesIntrinsics)
{
  const test::ScratchDirectory inputs("inputs"), with_file("camera_file"), course("course");
  const fs::path motion = short_motion(inputs);
  const std::string common = "track --motion " + motion.string() + " --points 3 --dt 0.05 --out ";
  const test::CommandResult run = test::run_vservo(common + with_file.path().string() + " --camera-params " +
                                                   pinhole_camera_file(inputs, "track.xml").string() +
                                                   " --camera-name sim");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(test::run_vservo(common + course.path().string()).exit_code, 0);

  // The course's tracked points (marker frame, metres).
  const std::vector<vpColVector> points{vpColVector({0.15, 0.15, 0}), vpColVector({-0.15, 0.15, 0}),
                                        vpColVector({0.15, -0.15, 0})};
  const std::vector<TargetRow> targets = targets_of(with_file), course_targets = targets_of(course);
  ASSERT_EQ(targets.size(), 3u);
  ASSERT_EQ(course_targets.size(), 3u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point2d want = projected(kPx, kPy, kU0, kV0, points[i], motion);
    EXPECT_NEAR(targets[i].desired.x, want.x, 1e-6) << targets[i].name;
    EXPECT_NEAR(targets[i].desired.y, want.y, 1e-6) << targets[i].name;
    const cv::Point2d course_want = projected(823, 823, 512, 384, points[i], motion);
    EXPECT_NEAR(course_targets[i].desired.x, course_want.x, 1e-6);
    EXPECT_NEAR(course_targets[i].desired.y, course_want.y, 1e-6);
  }
  // At step 1 the robot has not moved yet (step 0's error is 0): the error is the marker's
  // motion in normalised coordinates times the focal length.
  const auto steps = csv_rows(with_file / "steps.csv"), course_steps = csv_rows(course / "steps.csv");
  ASSERT_GE(steps.size(), 3u);
  ASSERT_GE(course_steps.size(), 3u);
  const auto column = std::find(steps[0].begin(), steps[0].end(), "err_max_px") - steps[0].begin();
  ASSERT_LT(static_cast<std::size_t>(column), steps[0].size());
  const double err = std::stod(steps[2].at(column)), course_err = std::stod(course_steps[2].at(column));
  ASSERT_GT(course_err, 1.0);
  EXPECT_NEAR(err / course_err, kPx / 823.0, 1e-9);
}

TEST(SimulatedCamera, AFileWithoutImageSizeOrWithOnlyADistortionIsRefusedInOneLine)
{
  const test::ScratchDirectory inputs("inputs"), out("out");
  const fs::path motion = short_motion(inputs);
  const std::string track = "track --motion " + motion.string() + " --points 1 --dt 0.05 --out " + out.path().string();
  const test::CommandResult no_size = test::run_vservo(track + " --camera-name sim --camera-params " +
                                                       pinhole_camera_file(inputs, "nosize.xml", false).string());
  EXPECT_EQ(no_size.exit_code, 1) << no_size.output;
  EXPECT_EQ(std::count(no_size.output.begin(), no_size.output.end(), '\n'), 1) << no_size.output;
  EXPECT_NE(no_size.output.find("no image size"), std::string::npos) << no_size.output;

  const fs::path distorted = inputs / "distorted.xml";
  std::ofstream(distorted) << "<?xml version=\"1.0\"?>\n<root><camera><name>Camera</name><image_width>1024"
                           << "</image_width><image_height>768</image_height><model><type>perspectiveProjWithDistortion"
                           << "</type><px>823</px><py>823</py><u0>512</u0><v0>384</v0><kud>-0.3</kud><kdu>0.3</kdu>"
                           << "</model></camera></root>\n";
  const test::CommandResult servo =
      test::run_vservo("servo --marker color --motion " + motion.string() + " --dt 0.05 --tau 0.02 --out " +
                       out.path().string() + " --camera-params " + distorted.string());
  EXPECT_EQ(servo.exit_code, 1) << servo.output;
  EXPECT_EQ(std::count(servo.output.begin(), servo.output.end(), '\n'), 1) << servo.output;
  EXPECT_NE(servo.output.find("perspectiveProjWithoutDistortion"), std::string::npos) << servo.output;
}

}  // namespace
}  // namespace vservo
