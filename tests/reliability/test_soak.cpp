// Soak: the closed loop's servo step for 100,000 steps on a random smooth marker motion,
// measured with noise and dropped frames (single drops and bursts). It must stay bounded,
// within every limit, finite and deterministic. Under `make test-sanitize` the same run is
// checked for leaks and undefined behaviour.

#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/control/Pa10KinematicModel.h>
#include <vservo/control/SimulatedRobot.h>
#include <vservo/control/ServoController.h>
#include <vservo/control/TargetPrediction.h>
#include <vservo/robot/PoseConversion.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/camera/CameraProjection.h>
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

std::vector<cv::Point2d> project(const std::vector<vpPoint> &points, const vpHomogeneousMatrix &camera_T_marker,
                                 bool &in_image)
{
  std::vector<cv::Point2d> pixels;
  in_image = true;
  for (const vpPoint &p : points) {
    vpColVector X(4);
    X[0] = p.get_oX(); X[1] = p.get_oY(); X[2] = p.get_oZ(); X[3] = 1;
    double u = 0, v = 0;
    in_image = project_to_pixel(course_camera().parameters, camera_T_marker * X, u, v) && inside_image(course_camera().image_size, u, v) && in_image;
    pixels.emplace_back(u, v);
  }
  return pixels;
}

// The features of the measured pixels, with the loop's default depth (0.5 m).
std::vector<vpFeaturePoint> features_of(const std::vector<cv::Point2d> &pixels)
{
  const vpCameraParameters camera = course_camera().parameters;
  std::vector<vpFeaturePoint> features(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i)
    features[i].buildFrom((pixels[i].x - camera.get_u0()) / camera.get_px(),
                          (pixels[i].y - camera.get_v0()) / camera.get_py(), 0.5);
  return features;
}

SoakResult soak(unsigned seed, Prediction prediction)
{
  std::mt19937 rng(seed);
  const SmoothMotion motion(rng);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::uniform_real_distribution<double> unit(0, 1);
  // The colour marker's four disc centres (about 0.1 m apart), marker frame.
  const std::vector<vpPoint> points{vpPoint(0.053, -0.053, 0), vpPoint(-0.053, -0.053, 0), vpPoint(-0.053, 0.053, 0),
                                    vpPoint(0.053, 0.053, 0)};
  const double dt = 0.05, tau = 0.01, lost_decay = 0.5;
  const auto model = std::make_shared<const Pa10KinematicModel>();
  SimulatedRobot arm(model, pa10_configuration(pa10_start_configuration()));
  RobotState state = model->state_at(arm.getPosition());
  bool in_image = true;
  const auto camera_T = [&](double t) { return state.world_T_camera.inverse() * motion.world_T_marker(t); };
  const std::vector<cv::Point2d> targets = project(points, camera_T(0), in_image);
  ServoController controller(features_of(targets), model->servo_type(), ServoStepOptions{});
  TargetPredictor predictor(prediction);
  const RobotLimits &limits = model->limits();

  SoakResult result;
  int burst = 0;
  vpColVector velocity(kPa10Joints, 0.0);
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * dt;
    const std::vector<cv::Point2d> exact = project(points, camera_T(t), in_image);
    for (std::size_t i = 0; i < exact.size(); ++i)
      result.max_err_px = std::max(result.max_err_px, cv::norm(exact[i] - targets[i]));
    if (burst == 0 && unit(rng) < 0.0005)
      burst = 10 + static_cast<int>(rng() % 30);  // the marker hidden for 0.5 to 2 s
    const bool dropped = !in_image || burst > 0 || unit(rng) < 0.03;
    burst = std::max(0, burst - 1);
    if (dropped) {
      ++result.dropped;
      predictor.forget();
      velocity = lost_decay * velocity;
    } else {
      std::vector<cv::Point2d> measured = exact;
      for (cv::Point2d &p : measured)
        p += cv::Point2d(noise(rng), noise(rng));
      const std::vector<vpPoint> seen = world_points(features_of(measured), state.world_T_camera);
      velocity = controller.step(*model, state, predictor.predict(seen), dt - tau).velocity;
    }
    for (unsigned int i = 0; i < kPa10Joints; ++i)
      result.max_velocity_ratio = std::max(result.max_velocity_ratio, std::abs(velocity[i]) / limits.velocity_max[i]);
    velocity = arm.setVelocity(vpRobot::JOINT_STATE, velocity, dt - tau);
    state = model->state_at(arm.getPosition());
    for (unsigned int i = 0; i < kPa10Joints; ++i) {
      const double q = state.configuration.joints[i];
      result.finite = result.finite && std::isfinite(q);
      result.within_position_limits =
          result.within_position_limits && q >= limits.position_min[i] && q <= limits.position_max[i];
    }
    ++result.steps;
  }
  for (unsigned int i = 0; i < kPa10Joints; ++i)
    result.final_q[i] = state.configuration.joints[i];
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
    EXPECT_LT(first.max_err_px, 100.0) << "tracking error must stay bounded";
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
