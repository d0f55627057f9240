// The tracking experiment and the `vservo fk` / `track` / `sweep` command-line contracts.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/SharedData.h"
#include <vservo/loop/TrackingExperiment.h>
#include <vservo/robot/Pa10Kinematics.h>

namespace vservo {
namespace {

using test::run_vservo;
using test::CommandResult;

std::string first_line(const std::filesystem::path &file)
{
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

const std::filesystem::path kProjectFast = test::source_dir() / "data" / "motions" / "fast.txt";

// The course's figures on its fast motion at dt 1 s (one step per pose, pixel error, z = 0.5 m,
// pseudo-inverse): about 60 px with 1 point; 60.1 and 94.1 px as this project has always
// measured them with the hand-written law, now on the vpServo task.
TEST(TrackingExperiment, ReproducesTheCourseFiguresOnTheFastMotion)
{
  VSERVO_REQUIRE_SHARED("motions/MarkerMotionFast.txt");
  const MarkerMotion motion = load_motion_file(test::shared_data_dir() / "motions" / "MarkerMotionFast.txt");
  for (const auto &[points, figure] : {std::pair<int, double>{1, 60.1}, {3, 94.1}}) {
    TrackingOptions options;
    options.camera = course_camera();
    options.points = points;
    options.dt = 1.0;
    const TrackingRun run = run_tracking(motion, options);
    EXPECT_TRUE(run.summary.tracked) << points << " point(s)";
    EXPECT_NEAR(run.summary.max_err_px, figure, 0.05) << points << " point(s)";
    EXPECT_EQ(run.summary.saturated_steps, 0) << points << " point(s)";
  }
}

TEST(TrackingExperiment, FreeCameraHasNoLimitsAndNoJoints)
{
  TrackingOptions options;
  options.camera = course_camera();
  options.points = 3;
  options.dt = 0.01;  // the arm saturates at this step (SmallTimeStepsSaturateAndGrowTheError)
  options.robot = RobotKind::camera;
  const TrackingRun run = run_tracking(load_motion_file(kProjectFast), options);
  EXPECT_TRUE(run.summary.tracked);
  EXPECT_EQ(run.summary.robot, "camera");
  EXPECT_EQ(run.summary.saturated_steps, 0);
  EXPECT_TRUE(std::isnan(run.steps.back().q[0]));
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(run.steps.back().tool[i], run.steps.back().camera[i]) << "the end effector is the camera";
}

// The marker passing behind the camera: the run stops there with that reason, and the last
// row holds the arm's true pose (not zeros).
TEST(TrackingExperiment, StopsWithTheTrueReasonAndPoseWhenAPointGoesBehindTheCamera)
{
  const vpHomogeneousMatrix camera = world_T_camera(make_pa10_model(), pa10_start_configuration());
  MarkerMotion motion;
  motion.name = "through";
  for (int k = 0; k < 6; ++k)  // from 0.5 m ahead to 0.5 m behind in one jump at pose 4
    motion.world_T_marker.push_back(camera * vpHomogeneousMatrix(0, 0, k < 4 ? 0.5 : -0.5, M_PI, 0, 0));
  TrackingOptions options;
  options.camera = course_camera();
  options.dt = 1.0;
  const TrackingRun run = run_tracking(motion, options);
  EXPECT_FALSE(run.summary.tracked);
  EXPECT_EQ(run.summary.lost_reason, "a tracked point is behind the camera at pose 5");
  ASSERT_EQ(run.steps.size(), 5u);
  const TrackingStep &last = run.steps.back();
  EXPECT_FALSE(last.in_front);
  const XyzRpy expected = xyz_rpy_from_pose(camera);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(last.camera[i], expected[i], 1e-9) << "the camera has not moved: the marker stayed put";
  EXPECT_NEAR(last.q[3], 1.80, 1e-9);
}

TEST(TrackingExperiment, ErrorAfterEachMoveIsMuchSmallerThanBefore)
{
  TrackingOptions options;
  options.camera = course_camera();
  options.points = 3;
  options.dt = 1.0;
  const TrackingRun run = run_tracking(load_motion_file(kProjectFast), options);
  ASSERT_TRUE(run.summary.tracked);
  EXPECT_EQ(run.steps.size(), 49u);
  EXPECT_DOUBLE_EQ(run.steps.front().err_max_px, 0.0);  // the targets are the first pose's pixels
  EXPECT_LT(run.summary.max_err_after_px, 0.3 * run.summary.max_err_px);
}

TEST(TrackingExperiment, SmallTimeStepsSaturateAndGrowTheError)
{
  TrackingOptions options;
  options.camera = course_camera();
  options.points = 1;
  options.dt = 1.0;
  const MarkerMotion motion = load_motion_file(kProjectFast);
  const TrackingSummary relaxed = run_tracking(motion, options).summary;
  options.dt = 0.005;
  const TrackingSummary tight = run_tracking(motion, options).summary;
  EXPECT_EQ(relaxed.saturated_steps, 0);
  EXPECT_GT(tight.saturated_steps, 0);
  EXPECT_GT(tight.max_err_px, relaxed.max_err_px);
}

TEST(VservoCommand, FkPrintsTheCameraPose)
{
  const CommandResult r = run_vservo("fk 0 -0.65 0 1.80 0 0.42 0");
  EXPECT_EQ(r.exit_code, 0);
  double x, y, z, roll, pitch, yaw;
  ASSERT_EQ(std::sscanf(r.output.c_str(), "%lf %lf %lf %lf %lf %lf", &x, &y, &z, &roll, &pitch, &yaw), 6)
      << r.output;
  EXPECT_NEAR(x, 0, 1e-6);
  EXPECT_NEAR(y, -0.319048, 1e-6);
  EXPECT_NEAR(z, 1.693589, 1e-6);
}

TEST(VservoCommand, BadArgumentsGiveOneLineAndANonZeroExit)
{
  const test::ScratchDirectory scratch;
  const std::pair<std::string, std::string> cases[] = {
      {"fk 0 0 0", "expected at least 7 Q argument(s), got 3"},
      {"fk 0 0 0 0 0 0 x", "joint angle Q7: expected a decimal number, got 'x'"},
      {"track --motion M --points 1 --dt 0 --out /tmp/x", "--dt must be in 0.001..10 s"},
      {"track --motion M --points 1 --dt nan --out /tmp/x", "--dt S (time step per pose, seconds): expected a decimal number, got 'nan'"},
      {"track --motion M --points 4 --dt 1 --out /tmp/x", "--points must be 1, 2 or 3, got '4'"},
      {"track --motion M --points 1 --dt 1", "missing --out DIR"},
      {"track --motion M --points 1 --dt 1 --out /tmp/x --limit soft", "--limit must be one of scale, clamp"},
      {"track --bogus 1", "unknown option --bogus"},
      {"track --motion /nonexistent.txt --points 1 --dt 1 --out " + (scratch / "badmotion").string(),
       "motion file /nonexistent.txt: no such file"},
      {"nonsense", "unknown command 'nonsense'"},
  };
  for (const auto &[arguments, expected] : cases) {
    const CommandResult r = run_vservo(arguments);
    EXPECT_NE(r.exit_code, 0) << arguments;
    EXPECT_NE(r.output.find(expected), std::string::npos) << arguments << " printed: " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << arguments << " printed: " << r.output;
  }
}

TEST(VservoCommand, TrackWritesTheContractedCsvFilesAndPlots)
{
  const test::ScratchDirectory scratch;
  const auto dir = scratch / "track";  // not there yet: track makes it
  const CommandResult r = run_vservo("track --motion " + kProjectFast.string() + " --points 3 --dt 0.1 --out " +
                                     dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(first_line(dir / "steps.csv"),
            "step,t,q1,q2,q3,q4,q5,q6,q7,tool_x,tool_y,tool_z,tool_roll,tool_pitch,tool_yaw,cam_x,cam_y,cam_z,"
            "cam_roll,cam_pitch,cam_yaw,err_max_px,err_after_max_px,vel_ratio_max,saturated");
  EXPECT_EQ(first_line(dir / "summary.csv"),
            "motion,points,dt,max_err_px,rms_err_px,max_err_after_px,saturated_steps,tracked,robot");
  for (const char *plot : {"joints.png", "tool_pose.png", "error.png"})
    EXPECT_GT(std::filesystem::file_size(dir / plot), 1000u) << plot;
  for (const auto &entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << "left behind: " << entry.path();
}

TEST(VservoCommand, SweepRunsEveryDtAndWritesTheTableAndPlot)
{
  const test::ScratchDirectory scratch;
  const auto dir = scratch / "sweep";  // not there yet: sweep makes it
  const CommandResult r = run_vservo("sweep --motion " + kProjectFast.string() + " --points 1,3 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(first_line(dir / "sweep.csv"), "motion,points,dt,max_err_px,rms_err_px,saturated_steps,tracked,robot");
  std::ifstream in(dir / "sweep.csv");
  std::string line;
  std::getline(in, line);
  int rows_1 = 0, rows_3 = 0;
  bool has_dt_1 = false, has_dt_005 = false;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string motion, points, dt;
    std::getline(fields, motion, ',');
    std::getline(fields, points, ',');
    std::getline(fields, dt, ',');
    (points == "1" ? rows_1 : rows_3)++;
    has_dt_1 = has_dt_1 || dt == "1";
    has_dt_005 = has_dt_005 || dt == "0.05";
  }
  EXPECT_GE(rows_1, 20);  // 1.00 .. 0.05 is 20 values
  EXPECT_GE(rows_3, 20);
  EXPECT_TRUE(has_dt_1);
  EXPECT_TRUE(has_dt_005);
  EXPECT_GT(std::filesystem::file_size(dir / "sweep.png"), 1000u);
}

}  // namespace
}  // namespace vservo
