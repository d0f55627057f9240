// SPDX-License-Identifier: GPL-2.0-or-later
// The tracking experiment: the course's figures, the free camera, a point passing behind the
// camera, and the error against the time step.

#include <filesystem>
#include <utility>

#include <gtest/gtest.h>

#include "support/SharedData.h"
#include <vservo/loop/TrackingExperiment.h>
#include <vservo/robot/Pa10Kinematics.h>

namespace vservo {
namespace {

const std::filesystem::path kProjectFast = test::source_dir() / "data" / "motions" / "fast.txt";

// The course's figures on its fast motion at dt 1 s (one step per pose, pixel error, z = 0.5 m,
// pseudo-inverse): about 60 px with 1 point; this project's law gives 60.1 px with 1 point and
// 94.1 px with 3.
TEST(TrackingExperiment, ReproducesTheCourseFiguresOnTheFastMotion)
{
  VSERVO_REQUIRE_SHARED("motions/MarkerMotionFast.txt");
  const MarkerMotion motion = load_motion_file(test::shared_data_dir() / "motions" / "MarkerMotionFast.txt");
  for (const auto &[points, figure] : {std::pair<int, double>{1, 60.1}, {3, 94.1}}) {
    TrackingOptions options;
    options.camera = course_camera();
    options.points = points;
    options.dt = 1.0;
    const LoopRun run = run_tracking(motion, options);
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
  const LoopRun run = run_tracking(load_motion_file(kProjectFast), options);
  EXPECT_TRUE(run.summary.tracked);
  EXPECT_EQ(run.summary.robot, "camera");
  EXPECT_EQ(run.summary.saturated_steps, 0);
  EXPECT_TRUE(std::isnan(run.steps.back().q_after_move[0]));
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(run.steps.back().tool_after[i], run.steps.back().camera_after[i]) << "the end effector is the camera";
}

// An error over the lost threshold stops the run, and the reason gives the threshold as it was
// given (not "2.500000").
TEST(TrackingExperiment, StopsWhenTheErrorExceedsTheThresholdAndSaysWhich)
{
  const vpHomogeneousMatrix camera = world_T_camera(make_pa10_model(), pa10_start_configuration());
  MarkerMotion motion;
  motion.name = "jump";
  for (int k = 0; k < 4; ++k)  // still, then 2 cm sideways at pose 3: some 30 px at 0.5 m
    motion.world_T_marker.push_back(camera * vpHomogeneousMatrix(k < 2 ? 0 : 0.02, 0, 0.5, M_PI, 0, 0));
  TrackingOptions options;
  options.camera = course_camera();
  options.lost_px = 2.5;
  const LoopRun run = run_tracking(motion, options);
  EXPECT_FALSE(run.summary.tracked);
  EXPECT_EQ(run.summary.lost_reason, "the error before the move exceeded 2.5 px at pose 3");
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
  const LoopRun run = run_tracking(motion, options);
  EXPECT_FALSE(run.summary.tracked);
  EXPECT_EQ(run.summary.lost_reason, "a tracked point is behind the camera at pose 5");
  ASSERT_EQ(run.steps.size(), 5u);
  const LoopStep &last = run.steps.back();
  EXPECT_FALSE(last.in_front);
  const XyzRpy expected = xyz_rpy_from_pose(camera);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(last.camera_after[i], expected[i], 1e-9) << "the camera has not moved: the marker stayed put";
  EXPECT_NEAR(last.q_after_move[3], 1.80, 1e-9);
}

TEST(TrackingExperiment, ErrorAfterEachMoveIsMuchSmallerThanBefore)
{
  TrackingOptions options;
  options.camera = course_camera();
  options.points = 3;
  options.dt = 1.0;
  const LoopRun run = run_tracking(load_motion_file(kProjectFast), options);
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
  const LoopSummary relaxed = run_tracking(motion, options).summary;
  options.dt = 0.005;
  const LoopSummary tight = run_tracking(motion, options).summary;
  EXPECT_EQ(relaxed.saturated_steps, 0);
  EXPECT_GT(tight.saturated_steps, 0);
  EXPECT_GT(tight.max_err_px, relaxed.max_err_px);
}

}  // namespace
}  // namespace vservo
