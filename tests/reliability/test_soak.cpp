// SPDX-License-Identifier: GPL-2.0-or-later
// Soak: the servo loop (ServoLoop) for 100,000 steps on a random smooth marker motion, on exact
// projections with pixel noise and dropped frames (single drops and bursts). It must stay bounded,
// within every limit, finite and deterministic. Under `make test-sanitize` the same run is
// checked for leaks and undefined behaviour.

#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/camera/CameraModel.h>
#include <vservo/control/RobotKind.h>
#include <vservo/loop/ExactProjections.h>
#include <vservo/loop/ServoLoop.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/sim/Scene.h>

namespace vservo {
namespace {

constexpr int kSteps = 100000;

struct SoakResult {
  JointVector final_q{};
  double max_err_px = 0;
  double max_velocity_ratio = 0;
  int dropped = 0;
  int steps = 0;
  bool finite = true;
  bool within_position_limits = true;
};

/// Marker pose at time t: the start pose moved by a sum of slow sinusoids per axis.
class SmoothMotion {
public:
  explicit SmoothMotion(std::mt19937 &rng)
  {
    std::uniform_real_distribution<double> unit(0, 1);
    for (int axis = 0; axis < 6; ++axis) {
      for (int k = 0; k < 3; ++k) {
        const double amplitude = axis < 3 ? 0.04 : 0.12;  // metres, radians
        terms_[axis][k] = {amplitude * unit(rng) / 3, 2 * M_PI / (15 + 60 * unit(rng)), 2 * M_PI * unit(rng)};
      }
    }
  }
  vpHomogeneousMatrix world_T_marker(double t) const
  {
    XyzRpy offset{};
    for (int axis = 0; axis < 6; ++axis)
      for (const Term &term : terms_[axis])
        offset[axis] += term.amplitude * (std::sin(term.omega * t + term.phase) - std::sin(term.phase));
    return pose_from_xyz_rpy({offset[0], offset[1], offset[2], offset[3], offset[4], offset[5]}) *
           marker_start_pose();
  }

private:
  struct Term {
    double amplitude, omega, phase;
  };
  std::array<std::array<Term, 3>, 6> terms_{};
};

SoakResult soak(unsigned seed, Prediction prediction)
{
  std::mt19937 rng(seed);
  const SmoothMotion smooth(rng);
  const double dt = 0.05;
  MarkerMotion motion;
  motion.name = "soak";
  for (int k = 0; k < kSteps; ++k)
    motion.world_T_marker.push_back(smooth.world_T_marker(k * dt));
  // The colour marker's four disc centres (about 0.1 m apart), marker frame.
  ServoedPoints points;
  points.names = {"p1", "p2", "p3", "p4"};
  points.in_marker = {vpColVector({0.053, -0.053, 0}), vpColVector({-0.053, -0.053, 0}),
                      vpColVector({-0.053, 0.053, 0}), vpColVector({0.053, 0.053, 0})};
  MeasurementNoise noise;
  noise.pixel_sigma = 0.5;
  noise.drop_probability = 0.03;
  noise.burst_probability = 0.0005;  // the marker hidden for 0.5 to 2 s
  noise.burst_min = 10;
  noise.burst_max = 39;
  noise.seed = seed;
  ExactProjections projections(motion, course_camera(), points, noise);
  ServoLoopOptions options;
  options.camera = course_camera();
  options.dt = dt;
  options.tau = 0.01;
  options.predict = prediction;
  options.model = PointModel::features;  // the features back-projected to the loop's default depth (0.5 m)
  options.lost_decay = 0.5;
  ServoRobot robot = make_robot(RobotKind::pa10, pa10_start_configuration());
  ServoLoop loop(projections, robot, points, options);
  const LoopRun run = run_servo_loop(loop);

  const RobotLimits &limits = run.limits;
  SoakResult result;
  result.steps = static_cast<int>(run.steps.size());
  result.dropped = run.summary.lost_frames;
  result.max_err_px = run.summary.max_err_px;
  result.max_velocity_ratio = run.summary.max_velocity_ratio;
  for (const LoopStep &step : run.steps) {
    for (unsigned int i = 0; i < kPa10Joints; ++i) {
      const double q = step.q_after_move[i];
      result.finite = result.finite && std::isfinite(q);
      result.within_position_limits =
          result.within_position_limits && q >= limits.position_min[i] && q <= limits.position_max[i];
    }
  }
  result.final_q = run.steps.back().q_after_move;
  return result;
}

TEST(Soak, HundredThousandStepsStayBoundedWithinLimitsAndDeterministic)
{
  for (const Prediction prediction : {Prediction::none, Prediction::pose}) {
    const SoakResult first = soak(42, prediction);
    EXPECT_EQ(first.steps, kSteps);
    EXPECT_TRUE(first.finite);
    EXPECT_TRUE(first.within_position_limits);
    EXPECT_LE(first.max_velocity_ratio, 1.0 + 1e-9);
    // The worst error is where a burst of up to 2 s without the marker meets the motion's
    // fastest stretch; from one noise seed to the next it varies by up to a factor of two.
    EXPECT_LT(first.max_err_px, 150.0) << "tracking error must stay bounded";
    EXPECT_GT(first.dropped, kSteps / 50) << "the soak must include dropped frames";
    // Determinism is checked once, on the law with the most state.
    if (prediction == Prediction::pose) {
      const SoakResult second = soak(42, prediction);
      for (int i = 0; i < kPa10Joints; ++i)
        EXPECT_EQ(first.final_q[i], second.final_q[i]) << "not deterministic at joint " << i + 1;
      EXPECT_EQ(first.max_err_px, second.max_err_px);
    }
    std::cout << "checked a " << kSteps << "-step closed loop (prediction " << prediction_name(prediction)
              << ", noise 0.5 px, " << first.dropped << " dropped frames): max error " << first.max_err_px
              << " px, max velocity ratio " << first.max_velocity_ratio
              << (prediction == Prediction::pose ? ", run twice with identical results" : "") << '\n';
  }
}

}  // namespace
}  // namespace vservo
