// SPDX-License-Identifier: GPL-2.0-or-later
// The adaptive predictor against motions whose next image is known exactly: constant
// acceleration of the twist (predicted to rounding), constant velocity with a jump (back to the
// constant-velocity predictor's error within five images), noise (deterministic), and losses.

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>

#include <vservo/control/AdaptivePrediction.h>
#include <vservo/control/TargetPrediction.h>

namespace vservo {
namespace {

std::vector<vpPoint> plate_points()
{
  return {vpPoint(0.1, 0, 1), vpPoint(-0.05, 0.08, 1.1), vpPoint(0, -0.1, 0.9), vpPoint(0.05, 0.05, 1)};
}

std::vector<vpPoint> moved(const vpHomogeneousMatrix &motion, const std::vector<vpPoint> &points)
{
  std::vector<vpPoint> out;
  for (const vpPoint &p : points) {
    const vpColVector w = motion * vpColVector({p.get_oX(), p.get_oY(), p.get_oZ(), 1});
    out.emplace_back(w[0], w[1], w[2]);
  }
  return out;
}

double worst_distance(const std::vector<vpPoint> &a, const std::vector<vpPoint> &b)
{
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::hypot(a[i].get_oX() - b[i].get_oX(), a[i].get_oY() - b[i].get_oY(),
                                       a[i].get_oZ() - b[i].get_oZ()));
  return worst;
}

// Images of the points under a per-step twist that starts at `twist` and changes by `change`
// each step: constant acceleration when `change` is not zero.
std::vector<std::vector<vpPoint>> images(const vpColVector &twist, const vpColVector &change, int count)
{
  std::vector<std::vector<vpPoint>> out{plate_points()};
  vpColVector v = twist;
  for (int k = 1; k < count; ++k, v += change)
    out.push_back(moved(vpExponentialMap::direct(v), out.back()));
  return out;
}

TEST(AdaptivePrediction, PredictsAConstantAccelerationOfTheTwistToRounding)
{
  const auto seen = images(vpColVector({0.002, -0.001, 0.001, 0.004, -0.002, 0.003}),
                           vpColVector({0.0004, 0.0002, -0.0003, 0.0008, 0.0005, -0.0006}), 30);
  AdaptivePrediction adaptive;
  TargetPredictor velocity(Prediction::pose);
  for (std::size_t k = 0; k + 1 < seen.size(); ++k) {
    const std::vector<vpPoint> predicted = adaptive.predict(seen[k]);
    const std::vector<vpPoint> by_velocity = velocity.predict(seen[k]);
    const double step = worst_distance(seen[k + 1], seen[k]);
    if (k >= 6) {
      EXPECT_TRUE(adaptive.used_acceleration()) << "image " << k;
      EXPECT_LT(worst_distance(predicted, seen[k + 1]), 1e-6 * step) << "image " << k;
      EXPECT_GT(worst_distance(by_velocity, seen[k + 1]), 1e-3 * step) << "constant velocity cannot";
    }
  }
}

TEST(AdaptivePrediction, RecoversFromAJumpOfVelocityWithinFiveImages)
{
  auto seen = images(vpColVector({0.003, 0.001, -0.002, 0.002, 0.004, -0.001}), vpColVector(6, 0.0), 20);
  const vpHomogeneousMatrix after_jump = vpExponentialMap::direct(vpColVector({-0.006, 0.004, 0.002, -0.005, 0.001, 0.006}));
  for (int k = 0; k < 20; ++k)
    seen.push_back(moved(after_jump, seen.back()));
  AdaptivePrediction adaptive;
  TargetPredictor velocity(Prediction::pose);
  for (std::size_t k = 0; k + 1 < seen.size(); ++k) {
    const double error = worst_distance(adaptive.predict(seen[k]), seen[k + 1]);
    const double cv_error = worst_distance(velocity.predict(seen[k]), seen[k + 1]);
    if (k >= 2 && (k < 19 || k >= 19 + 5)) {
      EXPECT_LT(error, cv_error + 1e-12) << "image " << k << ": the constant-velocity predictor's error " << cv_error;
    }
  }
}

TEST(AdaptivePrediction, IsDeterministicOnNoisyImages)
{
  const auto run = [](unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0, 1e-4);
    const auto seen = images(vpColVector({0.002, 0, 0.001, 0.003, 0, 0.002}), vpColVector({0.0002, 0, 0, 0, 0.0001, 0}), 60);
    AdaptivePrediction adaptive;
    std::vector<double> out;
    for (const std::vector<vpPoint> &image : seen) {
      std::vector<vpPoint> noisy;
      for (const vpPoint &p : image)
        noisy.emplace_back(p.get_oX() + noise(rng), p.get_oY() + noise(rng), p.get_oZ() + noise(rng));
      for (const vpPoint &p : adaptive.predict(noisy))
        out.push_back(p.get_oX());
    }
    return out;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(AdaptivePrediction, AfterThreeLostImagesItPredictsFiniteAndBoundedPoints)
{
  const auto seen = images(vpColVector({0.01, 0, 0, 0, 0.02, 0}), vpColVector({0.002, 0, 0, 0, 0, 0.001}), 12);
  TargetPredictor predictor(Prediction::adaptive);
  for (int k = 0; k < 8; ++k)
    predictor.predict(seen[static_cast<std::size_t>(k)]);
  for (int lost = 0; lost < 3; ++lost)
    predictor.forget();  // what the loop does on each image without the marker
  const std::vector<vpPoint> back = predictor.predict(seen[11]);
  EXPECT_LT(worst_distance(back, seen[11]), 1e-15) << "no history across the loss: the points as seen";
  const std::vector<vpPoint> next = predictor.predict(seen[11]);
  for (const vpPoint &p : next)
    EXPECT_TRUE(std::isfinite(p.get_oX()) && std::isfinite(p.get_oY()) && std::isfinite(p.get_oZ()));
  EXPECT_LT(worst_distance(next, seen[11]), 1e-12) << "a still image predicts no motion";
}

TEST(AdaptivePrediction, OneOrTwoPointsArePredictedPointByPoint)
{
  // x(k) = a + b k + c k^2 per coordinate: exact for the constant-acceleration model.
  AdaptivePrediction adaptive;
  const auto at = [](double k) {
    return std::vector<vpPoint>{vpPoint(0.1 + 0.01 * k + 0.002 * k * k, -0.05 * k, 1 + 0.001 * k * k),
                                vpPoint(-0.2 + 0.003 * k * k, 0.02 * k - 0.001 * k * k, 0.9)};
  };
  for (int k = 0; k < 12; ++k) {
    const std::vector<vpPoint> predicted = adaptive.predict(at(k));
    if (k >= 6) {
      EXPECT_LT(worst_distance(predicted, at(k + 1)), 1e-12) << "image " << k;
    }
  }
}

}  // namespace
}  // namespace vservo
