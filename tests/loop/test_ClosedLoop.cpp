// SPDX-License-Identifier: GPL-2.0-or-later
// The closed loop: deterministic for a fixed tau, lost-marker handling without jumps,
// velocity and joint limits respected, the predictions against the plain loop, the free
// camera, the per-frame delay and the tau measurement in tracking mode.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include <vservo/features/DetectorFactory.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/loop/DetectionTiming.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/MotionGenerator.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/Scene.h>
#include "support/SharedData.h"

namespace vservo {
namespace {

// The colour detector, blind on chosen frames (counted from 0 in call order).
class BlindFramesDetector : public MarkerDetector {
public:
  explicit BlindFramesDetector(std::set<int> blind) : inner_(make_detector("color")), blind_(std::move(blind)) {}
  std::string name() const override { return "color"; }
  MarkerDetection detect(const cv::Mat &image) override
  {
    return blind_.count(frame_++) ? MarkerDetection::not_found() : inner_->detect(image);
  }
  MarkerDetection track(const cv::Mat &image, const MarkerDetection &) override { return detect(image); }

private:
  std::unique_ptr<MarkerDetector> inner_;
  std::set<int> blind_;
  int frame_ = 0;
};

// The marker translating at constant velocity (world metres per step) from its start pose.
MarkerMotion straight_motion(const cv::Vec3d &per_step, int steps)
{
  MarkerMotion motion;
  motion.name = "straight";
  const XyzRpy start = xyz_rpy_from_pose(marker_start_pose());
  for (int k = 0; k < steps; ++k) {
    XyzRpy pose = start;
    for (int i = 0; i < 3; ++i)
      pose[i] += k * per_step[i];
    motion.poses.push_back(pose);
    motion.world_T_marker.push_back(pose_from_xyz_rpy(pose));
  }
  return motion;
}

struct Scene {
  MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  SceneRenderer renderer{course_camera(), artwork.image, draw_default_background()};
};

LoopRun run(Scene &scene, MarkerDetector &detector, const MarkerMotion &motion, const ClosedLoopOptions &options)
{
  return run_closed_loop(motion, scene.artwork, scene.renderer, detector, options);
}

TEST(ClosedLoop, DeterministicForFixedTau)
{
  Scene scene;
  const MarkerMotion motion = straight_motion({0.01, 0.0, 0.005}, 12);
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.dt = 0.1;
  options.tau = 0.02;
  for (const Prediction prediction : {Prediction::feed_forward, Prediction::pose}) {
    options.predict = prediction;
    const auto first_detector = make_detector("color");
    const auto second_detector = make_detector("color");
    const LoopRun a = run(scene, *first_detector, motion, options);
    const LoopRun b = run(scene, *second_detector, motion, options);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t k = 0; k < a.steps.size(); ++k) {
      EXPECT_EQ(a.steps[k].found, b.steps[k].found);
      EXPECT_EQ(a.steps[k].err_max_px, b.steps[k].err_max_px) << prediction_name(prediction) << " step " << k;
      EXPECT_EQ(a.steps[k].q_at_image, b.steps[k].q_at_image) << prediction_name(prediction) << " step " << k;
      EXPECT_EQ(a.steps[k].qd, b.steps[k].qd) << prediction_name(prediction) << " step " << k;
    }
    // The arm did move: the run is not trivially repeatable.
    EXPECT_GT(std::abs(a.steps.back().q_at_image[0] - a.steps.front().q_at_image[0]) +
                  std::abs(a.steps.back().q_at_image[1] - a.steps.front().q_at_image[1]),
              1e-3)
        << prediction_name(prediction);
  }
}

TEST(ClosedLoop, LostMarkerDecaysToRestAndResumes)
{
  Scene scene;
  const MarkerMotion motion = straight_motion({0.01, 0.0, 0.0}, 20);
  BlindFramesDetector detector({6, 7, 8, 9});
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.dt = 0.1;
  options.tau = 0.01;
  const LoopRun result = run(scene, detector, motion, options);
  EXPECT_EQ(result.summary.lost_frames, 4);
  EXPECT_FALSE(result.summary.tracked);
  const auto norm = [](const JointVector &v) {
    double s = 0;
    for (const double x : v)
      s += x * x;
    return std::sqrt(s);
  };
  for (int k = 6; k <= 9; ++k) {
    const LoopStep &lost = result.steps[k], &before = result.steps[k - 1];
    EXPECT_FALSE(lost.found);
    // Same direction as the last command, shrinking by the decay factor: no jump.
    EXPECT_NEAR(norm(lost.qd), options.lost_decay * norm(before.qd), 1e-9 * (1 + norm(before.qd))) << "step " << k;
    for (int i = 0; i < kPa10Joints; ++i)
      EXPECT_NEAR(lost.qd[i], options.lost_decay * before.qd[i], 1e-12) << "step " << k << " joint " << i + 1;
  }
  // Found again, the loop catches up: the lag the loss built up is gone by the end.
  EXPECT_TRUE(result.steps[10].found);
  EXPECT_GT(result.steps[10].err_max_px, 10 * result.steps[5].err_max_px);
  EXPECT_LT(result.steps.back().err_max_px, 0.01 * result.steps[10].err_max_px);
  EXPECT_LT(result.steps.back().err_max_px, 0.1);
}

TEST(ClosedLoop, VelocityAndJointLimitsHold)
{
  Scene scene;
  // The elbow (joint 4) starts 0.02 rad from its limit, the marker 0.5 m ahead of the camera
  // (facing it: its z axis towards the camera, as in the scene)
  // comes towards it 2.5 cm per step: backing off folds the elbow into its limit, and the
  // steps saturate the joint rates.
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.dt = 0.05;
  options.tau = 0.02;
  // Without the avoidance the least-norm step backs off with the elbow, into its limit.
  options.step.joint_limit_avoidance = false;
  const RobotLimits limits = make_pa10_model().limits;
  options.start_q[3] = limits.position_max[3] - 0.02;
  const vpHomogeneousMatrix camera = world_T_camera(make_pa10_model(), options.start_q);
  MarkerMotion motion;
  motion.name = "approach";
  for (int k = 0; k < 30; ++k)
    motion.world_T_marker.push_back(camera * vpHomogeneousMatrix(0, 0, 0.5 - 0.025 * std::min(k, 10), M_PI, 0, 0));
  const auto detector = make_detector("color");
  const LoopRun result = run(scene, *detector, motion, options);
  bool saturated = false;
  for (const LoopStep &s : result.steps) {
    saturated = saturated || s.saturated;
    for (int i = 0; i < kPa10Joints; ++i) {
      EXPECT_LE(std::abs(s.qd[i]), limits.velocity_max[i] * (1 + 1e-9)) << "step " << s.step << " joint " << i + 1;
      EXPECT_GE(s.q_at_image[i], limits.position_min[i] - 1e-12) << "step " << s.step << " joint " << i + 1;
      EXPECT_LE(s.q_at_image[i], limits.position_max[i] + 1e-12) << "step " << s.step << " joint " << i + 1;
    }
  }
  EXPECT_TRUE(saturated) << "the test motion should push the velocity limits";
  // Joint 4 is driven into the last 1 % of its range, never beyond it.
  EXPECT_LT(result.summary.min_joint_margin, 0.01) << "the test motion should press joint 4 toward its limit";
  EXPECT_EQ(result.summary.min_margin_joint, 4);
  EXPECT_LE(result.summary.max_velocity_ratio, 1 + 1e-9);
}

TEST(ClosedLoop, RejectsTauNotBelowDt)
{
  Scene scene;
  const auto detector = make_detector("color");
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.dt = 0.05;
  options.tau = 0.05;
  EXPECT_THROW(run(scene, *detector, straight_motion({0, 0, 0}, 2), options), std::invalid_argument);
}

// The colour marker translating at constant velocity (1.2 cm/step sideways, 0.6 cm/step in
// depth), dt 0.1 s, tau 10 ms: the runs the predictions are compared on.
LoopRun constant_velocity_run(Prediction prediction)
{
  Scene scene;
  const MarkerMotion motion = straight_motion({0.012, 0.0, 0.006}, 25);
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.dt = 0.1;
  options.tau = 0.01;
  options.predict = prediction;
  const auto detector = make_detector("color");
  return run(scene, *detector, motion, options);
}

TEST(ClosedLoop, FeedForwardBeatsThePlainLoopOnConstantVelocity)
{
  const LoopRun plain = constant_velocity_run(Prediction::none);
  const LoopRun ff = constant_velocity_run(Prediction::feed_forward);
  EXPECT_TRUE(plain.summary.tracked);
  EXPECT_TRUE(ff.summary.tracked);
  // Constant velocity: after the unavoidable first step the prediction removes most of the
  // lag (what remains comes from the constant-depth Jacobian's model error).
  EXPECT_LT(ff.steps.back().err_max_px, 0.2 * plain.steps.back().err_max_px);
  EXPECT_LT(ff.summary.rms_err_px, 0.5 * plain.summary.rms_err_px);
}

TEST(ClosedLoop, PosePredictionCancelsAConstantVelocity)
{
  const LoopRun none = constant_velocity_run(Prediction::none);
  const LoopRun pose = constant_velocity_run(Prediction::pose);
  EXPECT_TRUE(pose.summary.tracked);
  EXPECT_EQ(pose.summary.predict, "pose");
  // Step 1 lags (no velocity known yet), step 2 still carries step 1's lag; from then on
  // the extrapolated pose is where the marker goes: only detection noise remains.
  for (std::size_t k = 3; k < pose.steps.size(); ++k)
    EXPECT_LT(pose.steps[k].err_max_px, 0.5) << "step " << k;
  EXPECT_LT(pose.summary.rms_err_px, 0.3 * none.summary.rms_err_px);
  EXPECT_LE(pose.summary.max_velocity_ratio, 1 + 1e-9);
}

// The project's medium motion turns the marker by 0.6 rad roll, then pitches it at 0.47 rad/s.
// With three servoed points, steps scaled down as a whole by the velocity limits lagged the
// tag's tilt until its fourth corner was out of the image (step 101), and the AprilTag
// detector lost it. The default loop holds the tag past that point.
TEST(ClosedLoop, AprilTagFollowsTheMediumMotionsTilt)
{
  MarkerMotion motion = load_motion_file(test::source_dir() / "data" / "motions" / "medium.txt");
  motion.world_T_marker.resize(120);  // past step 101 and the pitch's end
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::apriltag);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const auto detector = make_detector("apriltag");
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.dt = 0.05;
  options.tau = 0.015;
  const LoopRun loop = run_closed_loop(motion, artwork, renderer, *detector, options);
  EXPECT_EQ(loop.summary.lost_frames, 0);
  EXPECT_TRUE(loop.summary.tracked);
  EXPECT_LT(loop.summary.max_err_px, 30.0);
  EXPECT_LE(loop.summary.max_velocity_ratio, 1.0 + 1e-9);
}

TEST(ClosedLoop, DtAutoIsTheSmallestGridStepOfAtLeastThreeTau)
{
  EXPECT_DOUBLE_EQ(dt_for_tau(0.0), 0.05);
  EXPECT_DOUBLE_EQ(dt_for_tau(0.003), 0.05);
  EXPECT_DOUBLE_EQ(dt_for_tau(0.05 / 3), 0.05);
  EXPECT_DOUBLE_EQ(dt_for_tau(0.0168), 0.1);
  EXPECT_DOUBLE_EQ(dt_for_tau(0.024), 0.1);
  EXPECT_DOUBLE_EQ(dt_for_tau(0.034), 0.15);
  for (double tau = 0.0; tau < 0.2; tau += 0.0013) {
    const double dt = dt_for_tau(tau);
    EXPECT_GE(dt, 3 * tau - 1e-12) << "tau " << tau;
    EXPECT_TRUE(dt < 0.05 + 1e-12 || dt - 0.05 < 3 * tau) << "tau " << tau << ": a smaller grid step would do";
  }
  EXPECT_THROW(dt_for_tau(-0.001), std::invalid_argument);
}

// The case the earlier rule (dt >= 2 tau) got wrong: the textured marker on the course's fast
// motion at tau 24 ms, given dt 0.05 s, hit the velocity limits for whole stretches, fell
// behind until a plate corner left the view and lost 4 frames. At dt auto it tracks.
TEST(ClosedLoop, TexturedMarkerTracksTheCourseFastMotionAtDtAuto)
{
  VSERVO_REQUIRE_SHARED("motions/MarkerMotionFast.txt");
  const MarkerMotion motion = load_motion_file(test::shared_data_dir() / "motions" / "MarkerMotionFast.txt");
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::texture);
  SceneRenderer renderer(course_camera(), artwork.image, draw_default_background());
  const auto detector = make_detector("texture");
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.tau = 0.024;
  options.dt = dt_for_tau(options.tau);
  const LoopRun loop = run_closed_loop(motion, artwork, renderer, *detector, options);
  EXPECT_EQ(loop.summary.lost_frames, 0);
  EXPECT_TRUE(loop.summary.tracked);
  EXPECT_LE(loop.summary.max_velocity_ratio, 1.0 + 1e-9);
}

// The ideal loops of tools/ff_bound.py, written again: a perfect camera where pose k-1 of the
// marker needed it (simple) or where the constant-velocity extrapolation of poses k-2 and k-1
// needed it (predictor); RMS over all poses of the worst point's distance to its first pixel.
std::pair<double, double> ideal_rms(const MarkerMotion &motion, const std::vector<vpColVector> &plate_points)
{
  const vpHomogeneousMatrix camera0 = world_T_camera(make_pa10_model(), pa10_start_configuration());
  const vpHomogeneousMatrix marker_T_camera = motion.world_T_marker.front().inverse() * camera0;
  const auto pixels = [&](const vpHomogeneousMatrix &camera, const vpHomogeneousMatrix &marker) {
    std::vector<cv::Point2d> out(plate_points.size());
    for (std::size_t i = 0; i < plate_points.size(); ++i)
      project_plate_point(course_camera().parameters, camera.inverse() * marker, plate_points[i], out[i]);
    return out;
  };
  const std::vector<cv::Point2d> targets = pixels(camera0, motion.world_T_marker.front());
  const auto error = [&](const vpHomogeneousMatrix &needed_by, std::size_t k) {
    const std::vector<cv::Point2d> seen = pixels(needed_by * marker_T_camera, motion.world_T_marker[k]);
    double worst = 0;
    for (std::size_t i = 0; i < seen.size(); ++i)
      worst = std::max(worst, cv::norm(seen[i] - targets[i]));
    return worst;
  };
  double simple = 0, predictor = 0;
  for (std::size_t k = 1; k < motion.world_T_marker.size(); ++k) {
    const vpHomogeneousMatrix &last = motion.world_T_marker[k - 1];
    vpHomogeneousMatrix extrapolated = last;
    if (k >= 2) {
      const vpHomogeneousMatrix &before = motion.world_T_marker[k - 2];
      extrapolated = vpHomogeneousMatrix(last.getTranslationVector() * 2.0 - before.getTranslationVector(),
                                         last.getRotationMatrix() * before.getRotationMatrix().inverse() *
                                             last.getRotationMatrix());
    }
    simple += std::pow(error(last, k), 2);
    predictor += std::pow(error(extrapolated, k), 2);
  }
  const double n = static_cast<double>(motion.world_T_marker.size());
  return {std::sqrt(simple / n), std::sqrt(predictor / n)};
}

MarkerMotion motion_of(const std::string &name, const std::vector<XyzRpy> &poses)
{
  MarkerMotion motion;
  motion.name = name;
  for (const XyzRpy &pose : poses) {
    motion.poses.push_back(pose);
    motion.world_T_marker.push_back(pose_from_xyz_rpy(pose));
  }
  return motion;
}

// Random smooth and piecewise-linear motions the loop was never run on, at the project's
// medium speed: the defaults stay within 1.25 x the ideal loop's RMS + 0.5 px, with and without
// prediction, on the arm and on the free camera.
TEST(ClosedLoop, DefaultsTrackMotionsTheyWereNotTunedOn)
{
  Scene scene;
  const auto detector = make_detector("color");
  const XyzRpy start = xyz_rpy_from_pose(marker_start_pose());
  {
    for (const MarkerMotion &motion : {motion_of("random_piecewise_101", sample_motion(start, random_motion_path(101), 120)),
                                       motion_of("random_smooth_202",
                                                 sample_smooth_motion(start, random_smooth_path(202), 120))}) {
      for (const RobotKind robot : {RobotKind::pa10, RobotKind::camera}) {
        for (const Prediction prediction : {Prediction::feed_forward, Prediction::none}) {
          ClosedLoopOptions options;
          options.camera = course_camera();
          options.tau = 0.003;
          options.robot = robot;
          options.predict = prediction;
          const LoopRun run = run_closed_loop(motion, scene.artwork, scene.renderer, *detector, options);
          const auto [simple, predictor] =
              ideal_rms(motion, servoed_marker_points(scene.artwork, scene.renderer.marker_plate(), options.points).in_marker);
          const double ideal = prediction == Prediction::none ? simple : predictor;
          const std::string what = motion.name + " " + robot_kind_name(robot) + " " + prediction_name(prediction);
          EXPECT_EQ(run.summary.lost_frames, 0) << what;
          EXPECT_LE(run.summary.max_velocity_ratio, 1 + 1e-9) << what;
          EXPECT_LE(run.summary.rms_err_px, 1.25 * ideal + 0.5) << what << ": ideal " << ideal << " px";
          EXPECT_GT(simple, 2.0) << what << ": the motion should be fast enough to test the loop";
          std::cout << what << ": rms " << run.summary.rms_err_px << " px, ideal " << ideal << " px\n";
        }
      }
    }
  }
}

TEST(ClosedLoop, FreeCameraFollowsWithoutJoints)
{
  Scene scene;
  const MarkerMotion motion = straight_motion({0.012, 0.0, 0.006}, 15);
  const auto detector = make_detector("color");
  ClosedLoopOptions options;
  options.camera = course_camera();
  options.dt = 0.1;
  options.tau = 0.01;
  options.robot = RobotKind::camera;
  const LoopRun run = run_closed_loop(motion, scene.artwork, scene.renderer, *detector, options);
  EXPECT_EQ(run.summary.robot, "camera");
  EXPECT_TRUE(run.summary.tracked);
  for (std::size_t k = 3; k < run.steps.size(); ++k)
    EXPECT_LT(run.steps[k].err_max_px, 0.5) << "step " << k << ": constant velocity, pose prediction";
  EXPECT_TRUE(std::isnan(run.steps[5].q_at_image[0])) << "no joints to log";
  EXPECT_EQ(run.summary.max_velocity_ratio, 0) << "no limits";
}

// A detector that takes a chosen time on chosen frames (others: as the colour detector).
class SlowFramesDetector : public MarkerDetector {
public:
  SlowFramesDetector() : inner_(make_detector("color")) {}
  std::string name() const override { return "color"; }
  MarkerDetection detect(const cv::Mat &image) override { return wait(inner_->detect(image)); }
  MarkerDetection track(const cv::Mat &image, const MarkerDetection &previous) override
  {
    ++tracked_;
    return wait(inner_->track(image, previous));
  }
  int tracked() const { return tracked_; }

private:
  MarkerDetection wait(MarkerDetection d)
  {
    if (frame_++ == 4)
      std::this_thread::sleep_for(std::chrono::milliseconds(600));  // longer than the step
    return d;
  }
  std::unique_ptr<MarkerDetector> inner_;
  int frame_ = 0, tracked_ = 0;
};

TEST(ClosedLoop, PerFrameDelayIsEachFramesDetectionTime)
{
  Scene scene;
  const MarkerMotion motion = straight_motion({0.004, 0.0, 0.0}, 8);
  SlowFramesDetector detector;
  ClosedLoopOptions options;
  options.camera = course_camera();
  // A step five times the usual detection time on a loaded machine, so that only the slow frame
  // outlasts it; the property below holds whatever the load.
  options.dt = 0.5;
  options.tau_per_frame = true;
  const LoopRun run = run_closed_loop(motion, scene.artwork, scene.renderer, detector, options);
  for (const LoopStep &s : run.steps)
    EXPECT_EQ(s.tau_ms, s.detect_ms) << "step " << s.step;
  EXPECT_GT(run.steps[4].tau_ms, options.dt * 1e3);
  // A detection that outlasted its step left no time to move: the arm held still.
  for (const LoopStep &s : run.steps) {
    if (s.tau_ms < options.dt * 1e3)
      continue;
    for (int i = 0; i < kPa10Joints; ++i)
      EXPECT_EQ(s.qd[i], 0.0) << "step " << s.step << ", joint " << i + 1;
  }
  ASSERT_LT(run.steps[3].tau_ms, options.dt * 1e3);
  EXPECT_NE(run.steps[3].qd[0], 0.0) << "a frame detected within its step moves";
  double mean = 0;
  for (const LoopStep &s : run.steps)
    mean += s.tau_ms / 1e3 / static_cast<double>(run.steps.size());
  EXPECT_NEAR(run.summary.tau, mean, 1e-12);
}

TEST(ClosedLoop, TauAutoTimesTheDetectorInTrackingMode)
{
  Scene scene;
  const MarkerMotion motion = straight_motion({0.01, 0.0, 0.0}, 30);
  SlowFramesDetector detector;
  const double tau = measure_detection_time(motion, scene.renderer, detector, 10);
  EXPECT_GT(tau, 0);
  EXPECT_LT(tau, 1.0);
  EXPECT_EQ(detector.tracked(), 10) << "each measured frame is a track() from the previous view";
}

}  // namespace
}  // namespace vservo
