// SPDX-License-Identifier: GPL-2.0-or-later
// The one servo loop (src/loop/ServoLoop): `vservo servo` on it gives main's steps.csv of
// commit 12698bc, built as this build is (static or shared libraries), to 1e-9 for the PA10 and
// the free camera; the camera twist it logs is the
// executed velocity's, against the arm's geometric Jacobian and the free camera's exponential
// map; a source without truth whose frames run out sets the run's length; exact projections
// with noise and drops repeat from their seed and never drop the first frame; on a static
// target the free camera's error falls exponentially, step by step of the loop.

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/SharedData.h"
#include "support/TestFiles.h"
#include <vservo/camera/CameraProjection.h>
#include <vservo/control/FreeCamera.h>
#include <vservo/control/FreeCameraModel.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/io/CsvCells.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/loop/ExactProjections.h>
#include <vservo/loop/RenderedScene.h>
#include <vservo/loop/ServoLoop.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/Scene.h>

namespace vservo {
namespace {

const std::filesystem::path kSmoothFast = test::source_dir() / "data" / "motions" / "smooth_fast.txt";

// The references of main at 12698bc: its static and its shared build round differently (a
// difference of 1e-7 in a joint velocity at step 6, which the closed loop carries on), so each
// build is compared with main's build of its own kind (tests/CMakeLists.txt defines VSERVO_TEST_SHARED_LIBS).
std::filesystem::path main_12698bc_steps(const std::string &robot)
{
  const char *const linkage = VSERVO_TEST_SHARED_LIBS ? "shared" : "static";
  return test::source_dir() / "tests" / "data" / "servo_main_12698bc" / linkage / (robot + "_steps.csv");
}

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path &path)
{
  std::vector<std::vector<std::string>> rows;
  for (const std::string &line : test::read_lines(path))
    rows.push_back(csv::split_cells(line));
  return rows;
}

TEST(ServoLoop, StepsCsvIsMainsAt12698bc)
{
  const test::ScratchDirectory scratch;
  for (const std::string robot : {"pa10", "camera"}) {
    const std::filesystem::path out = scratch / robot;
    const test::CommandResult r = test::run_vservo("servo --marker color --motion " + kSmoothFast.string() +
                                                   " --dt 0.05 --tau 0.003 --robot " + robot + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto reference = csv_rows(main_12698bc_steps(robot));
    const auto now = csv_rows(out / "steps.csv");
    ASSERT_EQ(now.size(), reference.size()) << robot;
    const std::vector<std::string> &header = reference.front();
    ASSERT_EQ(std::vector<std::string>(now.front().begin(), now.front().begin() + static_cast<long>(header.size())),
              header)
        << robot << ": main's columns first, in main's order";
    EXPECT_EQ(std::vector<std::string>(now.front().begin() + static_cast<long>(header.size()), now.front().end()),
              (std::vector<std::string>{"vx", "vy", "vz", "wx", "wy", "wz"}));
    for (std::size_t row = 1; row < reference.size(); ++row) {
      ASSERT_EQ(now[row].size(), now.front().size()) << robot << " row " << row;
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (header[c] == "detect_ms")  // the detector's measured wall time
          continue;
        const std::string &was = reference[row][c], &is = now[row][c];
        if (was.empty() || is.empty()) {
          EXPECT_EQ(is, was) << robot << " row " << row << " column " << header[c];
          continue;
        }
        const double a = std::stod(was), b = std::stod(is);
        EXPECT_NEAR(b, a, 1e-9 * std::max(1.0, std::abs(a))) << robot << " row " << row << " column " << header[c];
      }
    }
  }
}

struct Scene {
  MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer{course_camera(), artwork.image, draw_default_background()};
};

MarkerMotion first_poses(const MarkerMotion &motion, std::size_t count)
{
  MarkerMotion out = motion;
  out.world_T_marker.resize(count);
  if (!out.poses.empty())
    out.poses.resize(count);
  return out;
}

ClosedLoopOptions loop_options(RobotKind robot)
{
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.robot = robot;
  options.tau = 0.003;
  return options;
}

TEST(ServoLoop, LogsTheCameraTwistOfTheExecutedVelocity)
{
  Scene scene;
  const auto detector = make_detector("color");
  const MarkerMotion motion = first_poses(load_motion_file(kSmoothFast), 12);
  const Pa10Model pa10 = make_pa10_model();
  const LoopRun arm = run_closed_loop(motion, scene.artwork, scene.renderer, *detector, loop_options(RobotKind::pa10));
  double largest = 0;
  for (const LoopStep &s : arm.steps) {
    vpColVector qd(kPa10Joints);
    for (unsigned int i = 0; i < kPa10Joints; ++i)
      qd[i] = s.qd[i];
    const vpColVector twist = camera_jacobian_camera(pa10, s.q_at_image) * qd;
    for (unsigned int i = 0; i < 6; ++i)
      EXPECT_NEAR(s.camera_twist[i], twist[i], 1e-12) << "step " << s.step << " component " << i;
    largest = std::max(largest, twist.frobeniusNorm());
  }
  EXPECT_GT(largest, 1e-3) << "the arm moved";

  const ClosedLoopOptions free = loop_options(RobotKind::camera);
  const LoopRun camera = run_closed_loop(motion, scene.artwork, scene.renderer, *detector, free);
  for (std::size_t k = 1; k < camera.steps.size(); ++k) {
    const LoopStep &before = camera.steps[k - 1], &s = camera.steps[k];
    const vpColVector twist(std::vector<double>(s.camera_twist.begin(), s.camera_twist.end()));
    const vpHomogeneousMatrix expected =
        pose_from_xyz_rpy(before.camera_after) * vpExponentialMap::direct(twist, free.dt - free.tau);
    const XyzRpy pose = xyz_rpy_from_pose(expected);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(s.camera_after[i], pose[i], 1e-9) << "step " << k << ": the camera moved by its logged twist";
  }
}

// A source as a video file is: images with no truth, and as many as it has.
class FramesWithoutTruth final : public ImageSource {
public:
  FramesWithoutTruth(RenderedScene &scene, std::size_t frames) : scene_(scene), frames_(frames) {}
  std::optional<Acquisition> acquire(std::size_t k, const vpHomogeneousMatrix &world_T_camera) override
  {
    if (k >= frames_)
      return std::nullopt;
    std::optional<Acquisition> frame = scene_.acquire(k, world_T_camera);
    frame->truth.reset();
    return frame;
  }
  std::size_t expected_frames() const override { return 0; }
  std::string name() const override { return "video.avi"; }

private:
  RenderedScene &scene_;
  std::size_t frames_;
};

TEST(ServoLoop, ASourceWithoutTruthSetsTheRunLengthAndLeavesTheTrueErrorsOut)
{
  Scene scene;
  const auto detector = make_detector("color");
  const MarkerMotion motion = first_poses(load_motion_file(kSmoothFast), 12);
  RenderedScene rendered(motion, scene.renderer);
  FramesWithoutTruth video(rendered, 7);
  ServoRobot robot = make_robot(RobotKind::pa10, pa10_start_configuration());
  const ServoedPoints points = servoed_marker_points(scene.artwork, scene.renderer.marker_plate(), 4);
  ServoLoop loop(video, robot, points, loop_options(RobotKind::pa10),
                 LoopDetector{*detector, scene.artwork, scene.renderer.marker_plate()});
  const LoopRun run = run_servo_loop(loop);
  ASSERT_EQ(run.steps.size(), 7u) << "the source's frames set the length";
  EXPECT_FALSE(loop.step()) << "an ended source stays ended";
  EXPECT_TRUE(run.exact_targets.empty());
  EXPECT_EQ(run.summary.motion, "video.avi");
  EXPECT_TRUE(std::isnan(run.summary.max_err_px));
  EXPECT_TRUE(std::isnan(run.summary.rms_err_px));
  EXPECT_TRUE(run.summary.tracked);
  for (const LoopStep &s : run.steps) {
    EXPECT_TRUE(s.found) << "step " << s.step;
    EXPECT_TRUE(std::isnan(s.err_max_px) && std::isnan(s.det_err_max_px)) << "step " << s.step;
  }

  // The same frames with their truth: the same commands, and the errors measured.
  const LoopRun truth = run_closed_loop(first_poses(motion, 7), scene.artwork, scene.renderer, *detector,
                                        loop_options(RobotKind::pa10));
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    EXPECT_EQ(run.steps[k].qd, truth.steps[k].qd) << "step " << k;
    EXPECT_FALSE(std::isnan(truth.steps[k].err_max_px));
  }
}

// The summary's RMS after settling is the RMS of the steps' own errors from step 5 on, and not a
// number for a run that ends before.
TEST(ServoLoop, TheRmsAfterSettlingLeavesTheFirstFiveStepsOut)
{
  Scene scene;
  const auto detector = make_detector("color");
  const MarkerMotion motion = first_poses(load_motion_file(kSmoothFast), 12);
  const LoopRun run = run_closed_loop(motion, scene.artwork, scene.renderer, *detector, loop_options(RobotKind::pa10));
  double sum = 0, sum_settled = 0;
  for (const LoopStep &s : run.steps) {
    sum += s.err_max_px * s.err_max_px;
    if (s.step >= 5)
      sum_settled += s.err_max_px * s.err_max_px;
  }
  EXPECT_NEAR(run.summary.rms_err_px, std::sqrt(sum / 12), 1e-12);
  EXPECT_NEAR(run.summary.rms_err_px_after_settling, std::sqrt(sum_settled / 7), 1e-12);
  EXPECT_GT(run.summary.rms_err_px, run.summary.rms_err_px_after_settling) << "the start at full speed counts most";

  const LoopRun short_run =
      run_closed_loop(first_poses(motion, 5), scene.artwork, scene.renderer, *detector, loop_options(RobotKind::pa10));
  EXPECT_TRUE(std::isnan(short_run.summary.rms_err_px_after_settling));
}

TEST(ServoLoop, DesiredFeaturesGivenNeedNoFirstFrame)
{
  Scene scene;
  const auto detector = make_detector("color");
  const MarkerMotion motion = first_poses(load_motion_file(kSmoothFast), 4);
  ClosedLoopOptions options = loop_options(RobotKind::pa10);
  const LoopRun first = run_closed_loop(motion, scene.artwork, scene.renderer, *detector, options);
  options.desired = first.targets;
  const LoopRun given = run_closed_loop(motion, scene.artwork, scene.renderer, *detector, options);
  EXPECT_EQ(given.targets, first.targets);
  for (std::size_t k = 0; k < first.steps.size(); ++k)
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(given.steps[k].camera_twist[i], first.steps[k].camera_twist[i], 1e-12) << "step " << k;
  options.desired.pop_back();
  EXPECT_THROW(run_closed_loop(motion, scene.artwork, scene.renderer, *detector, options), std::invalid_argument);
}

// A static marker, the free camera displaced a little from where its desired features were
// seen: with the true depths, one task evaluation per step and gain lambda dt, each step of the
// loop removes that fraction of the feature error, so it falls by 1 - lambda dt per step. The
// error is measured independently, by projecting the points from the camera pose after each move.
TEST(ServoLoop, FreeCameraConvergesExponentiallyOnAStaticTarget)
{
  const double lambda = 4.0, dt = 0.05;
  MarkerMotion motion;
  motion.name = "still";
  motion.world_T_marker.assign(11, marker_start_pose());
  ServoedPoints points;
  points.in_marker = {vpColVector({0.05, 0.05, 0}), vpColVector({-0.05, 0.04, 0.01}),
                      vpColVector({-0.04, -0.05, 0}), vpColVector({0.06, -0.05, -0.02})};
  points.names = {"a", "b", "c", "d"};
  const CameraModel camera = course_camera();
  const vpHomogeneousMatrix start = world_T_camera(make_pa10_model(), pa10_start_configuration());
  const auto seen_from = [&](const vpHomogeneousMatrix &world_T_cam) {
    return project_object_points(camera, world_T_cam.inverse() * marker_start_pose(), points.in_marker);
  };
  const ExactProjection desired = seen_from(start);
  const auto error_at = [&](const vpHomogeneousMatrix &world_T_cam) {
    const std::vector<cv::Point2d> now = seen_from(world_T_cam).normalised;
    double sum = 0;
    for (std::size_t i = 0; i < now.size(); ++i)
      sum += std::pow(now[i].x - desired.normalised[i].x, 2) + std::pow(now[i].y - desired.normalised[i].y, 2);
    return std::sqrt(sum);
  };

  ServoLoopOptions options;
  options.camera = camera;
  options.dt = dt;
  options.robot = RobotKind::camera;
  options.predict = Prediction::none;
  options.depth = DepthSource::truth;
  options.model = PointModel::features;
  options.step.iterations = 1;
  options.step.gain = lambda * dt;
  options.step.joint_limit_avoidance = false;
  options.desired = desired.pixels;

  const vpHomogeneousMatrix displaced =
      start * vpExponentialMap::direct(vpColVector({0.002, -0.001, 0.003, 0.002, -0.003, 0.004}), 1.0);
  ServoRobot robot{std::make_shared<FreeCameraModel>(), std::make_unique<FreeCamera>(displaced)};
  ExactProjections source(motion, camera, points);
  ServoLoop loop(source, robot, points, options);
  const LoopRun run = run_servo_loop(loop);
  ASSERT_EQ(run.steps.size(), motion.world_T_marker.size());
  double before = error_at(displaced);
  ASSERT_GT(before, 1e-3);
  for (const LoopStep &s : run.steps) {
    const double after = error_at(pose_from_xyz_rpy(s.camera_after));
    EXPECT_NEAR(after / before, 1 - lambda * dt, 1e-3) << "step " << s.step;
    before = after;
  }
}

TEST(ExactProjections, NoiseAndDropsRepeatFromTheSeedAndSpareTheFirstFrame)
{
  MarkerMotion motion;
  motion.name = "still";
  motion.world_T_marker.assign(400, marker_start_pose());
  ServoedPoints points;
  points.in_marker = {vpColVector({0.05, 0.05, 0}), vpColVector({-0.05, 0.05, 0})};
  MeasurementNoise noise;
  noise.pixel_sigma = 0.5;
  noise.drop_probability = 0.2;
  noise.burst_probability = 0.01;
  noise.seed = 7;
  const vpHomogeneousMatrix camera = world_T_camera(make_pa10_model(), pa10_start_configuration());
  const auto frames = [&](unsigned seed) {
    MeasurementNoise n = noise;
    n.seed = seed;
    ExactProjections source(motion, course_camera(), points, n);
    std::vector<MeasuredPoints> out;
    while (const std::optional<Acquisition> frame = source.acquire(out.size(), camera))
      out.push_back(*frame->measured);
    return out;
  };
  const std::vector<MeasuredPoints> a = frames(7), b = frames(7), c = frames(8);
  ASSERT_EQ(a.size(), 400u);
  EXPECT_TRUE(a.front().found);
  int dropped = 0;
  bool differs = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].found, b[k].found);
    dropped += a[k].found ? 0 : 1;
    if (a[k].found) {
      EXPECT_EQ(a[k].normalised, b[k].normalised);
    }
    differs = differs || a[k].found != c[k].found;
  }
  EXPECT_GT(dropped, 80) << "drops at 20 % plus bursts";
  EXPECT_LT(dropped, 300);
  EXPECT_TRUE(differs) << "another seed, other drops";
  const ExactProjection exact =
      project_object_points(course_camera(), camera.inverse() * marker_start_pose(), points.in_marker);
  const double f = course_camera().parameters.get_px();
  EXPECT_NEAR(a.front().normalised[0].x * f, exact.normalised[0].x * f, 3.0) << "noise of 0.5 px";
}

}  // namespace
}  // namespace vservo
