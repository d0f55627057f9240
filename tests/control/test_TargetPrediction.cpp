// SPDX-License-Identifier: GPL-2.0-or-later
// The target prediction: exact on constant-velocity motions (a screw repeated each step).

#include <vector>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>

#include <vservo/control/TargetPrediction.h>

namespace vservo {
namespace {

TEST(TargetPrediction, ExtrapolatesConstantVelocityMotionsExactly)
{
  // A rigid motion repeated each step (a screw), applied to three non-collinear points.
  const vpHomogeneousMatrix motion = vpExponentialMap::direct(vpColVector({0.01, -0.02, 0.005, 0.03, -0.02, 0.04}), 1.0);
  std::vector<vpPoint> now{vpPoint(0.1, 0, 1), vpPoint(-0.05, 0.08, 1.1), vpPoint(0, -0.1, 0.9), vpPoint(0.05, 0.05, 1)};
  const auto moved = [&](const std::vector<vpPoint> &points) {
    std::vector<vpPoint> out;
    for (const vpPoint &p : points) {
      const vpColVector w = motion * vpColVector({p.get_oX(), p.get_oY(), p.get_oZ(), 1});
      out.emplace_back(w[0], w[1], w[2]);
    }
    return out;
  };
  TargetPredictor rigid(Prediction::pose), per_point(Prediction::feed_forward), none(Prediction::none);
  for (TargetPredictor *p : {&rigid, &per_point, &none}) {
    const std::vector<vpPoint> first = p->predict(now);
    EXPECT_EQ(first[0].get_oX(), now[0].get_oX()) << "no history: the points stay";
  }
  const std::vector<vpPoint> next = moved(now), after = moved(next);
  const std::vector<vpPoint> predicted = rigid.predict(next);
  const std::vector<vpPoint> linear = per_point.predict(next);
  const std::vector<vpPoint> held = none.predict(next);
  for (std::size_t i = 0; i < now.size(); ++i) {
    EXPECT_NEAR(predicted[i].get_oX(), after[i].get_oX(), 1e-12);
    EXPECT_NEAR(predicted[i].get_oY(), after[i].get_oY(), 1e-12);
    EXPECT_NEAR(predicted[i].get_oZ(), after[i].get_oZ(), 1e-12);
    // Per point: the displacement repeated, exact up to the chord of the rotation.
    EXPECT_NEAR(linear[i].get_oX(), 2 * next[i].get_oX() - now[i].get_oX(), 1e-15);
    EXPECT_NEAR(linear[i].get_oX(), after[i].get_oX(), 5e-3);
    EXPECT_EQ(held[i].get_oX(), next[i].get_oX());
  }
  rigid.forget();
  EXPECT_EQ(rigid.predict(after)[0].get_oX(), after[0].get_oX()) << "after forget() no history";
}

}  // namespace
}  // namespace vservo
