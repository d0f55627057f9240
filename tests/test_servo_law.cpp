// The image Jacobian and the least-norm servo law, each against an independent formulation.

#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include "robot/ImageJacobian.h"
#include "robot/Pa10Kinematics.h"
#include "robot/ServoLaw.h"
#include "sim/Scene.h"

namespace vservo {
namespace {

constexpr double kF = 823.0;

TEST(ImageJacobian, EqualsViSPInteractionMatrixInPixelUnits)
{
  const double u = 130, v = -75, z = 0.7;
  vpFeaturePoint feature;
  feature.buildFrom(u / kF, v / kF, z);
  const vpMatrix L = feature.interaction();  // normalised coordinates
  const vpMatrix J = point_image_jacobian(u, v, z, kF);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 6; ++c)
      EXPECT_NEAR(J[r][c], kF * L[r][c], 1e-9) << r << "," << c;
}

TEST(ImageJacobian, MatchesTheNumericDerivativeOfTheProjection)
{
  // A point fixed in the scene, seen from a camera that moves by a small screw.
  const vpColVector point = [] {
    vpColVector p(4);
    p[0] = 0.08; p[1] = -0.05; p[2] = 0.6; p[3] = 1;
    return p;
  }();
  const auto pixel = [&](const vpColVector &screw) {
    const vpHomogeneousMatrix c0_T_c1 = vpExponentialMap::direct(screw, 1.0);
    const vpColVector in_c1 = c0_T_c1.inverse() * point;
    return std::make_pair(kF * in_c1[0] / in_c1[2], kF * in_c1[1] / in_c1[2]);
  };
  const auto [u, v] = pixel(vpColVector(6, 0.0));
  const vpMatrix J = point_image_jacobian(u, v, point[2], kF);
  const double h = 1e-7;
  for (int c = 0; c < 6; ++c) {
    vpColVector plus(6, 0.0), minus(6, 0.0);
    plus[c] = h;
    minus[c] = -h;
    const auto [up, vp] = pixel(plus);
    const auto [um, vm] = pixel(minus);
    EXPECT_NEAR(J[0][c], (up - um) / (2 * h), 1e-3) << "column " << c;
    EXPECT_NEAR(J[1][c], (vp - vm) / (2 * h), 1e-3) << "column " << c;
  }
}

std::vector<PointDisplacement> some_points()
{
  return {{40, -30, 0.5, 3, -2}, {-120, 90, 0.5, -1.5, 4}, {200, 160, 0.5, 2.5, 1}};
}

TEST(ServoLaw, EqualsViSPServoInEyeInHandWithTheSameJacobians)
{
  const Pa10Model model = make_pa10_model();
  const JointVector q = pa10_start_configuration();
  const std::vector<PointDisplacement> points = some_points();

  // vpServo works in normalised coordinates: e = s - s*, qdot = -lambda (L cVe eJe)^+ e.
  vpServo task;
  task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  task.setLambda(1.0);
  task.set_cVe(vpVelocityTwistMatrix());  // the Jacobian below is already the camera's
  task.set_eJe(camera_jacobian_camera(model, q));
  std::vector<vpFeaturePoint> current(points.size()), desired(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PointDisplacement &p = points[i];
    current[i].buildFrom(p.u / kF, p.v / kF, p.z);
    desired[i].buildFrom((p.u + p.du) / kF, (p.v + p.dv) / kF, p.z);
    task.addFeature(current[i], desired[i]);
  }
  const vpColVector expected = task.computeControlLaw();
  const JointVector dq = image_jacobian_step(model, q, points, kF, 0.0);
  for (int i = 0; i < kPa10Joints; ++i)
    EXPECT_NEAR(dq[i], expected[i], 1e-9) << "joint " << i + 1;
}

TEST(ServoLaw, IsTheLeastNormSolutionOfTheNormalEquations)
{
  const Pa10Model model = make_pa10_model();
  const JointVector q = pa10_start_configuration();
  for (std::size_t n = 1; n <= 3; ++n) {
    std::vector<PointDisplacement> points = some_points();
    points.resize(n);
    const vpMatrix Z = image_to_joint_jacobian(model, q, points, kF);
    vpColVector du(static_cast<unsigned>(2 * n));
    for (std::size_t i = 0; i < n; ++i) {
      du[2 * i] = points[i].du;
      du[2 * i + 1] = points[i].dv;
    }
    // dq = Z^T (Z Z^T)^-1 du, written out with an explicit inverse.
    const vpColVector expected = Z.t() * (Z * Z.t()).inverseByLU() * du;
    const JointVector dq = image_jacobian_step(model, q, points, kF, 0.0);
    for (int i = 0; i < kPa10Joints; ++i)
      EXPECT_NEAR(dq[i], expected[i], 1e-9) << n << " points, joint " << i + 1;
  }
}

TEST(ServoLaw, OneStepRemovesASmallStaticDisplacement)
{
  const Pa10Model model = make_pa10_model();
  JointVector q = pa10_start_configuration();
  const vpCameraParameters camera = scene_camera();
  const std::vector<vpPoint> marker_points = tracked_marker_points(3);
  const auto project = [&](const JointVector &joints, const vpHomogeneousMatrix &world_T_marker) {
    std::vector<std::pair<double, double>> pixels;
    const vpHomogeneousMatrix c_T_m = world_T_camera(model, joints).inverse() * world_T_marker;
    for (const vpPoint &p : marker_points) {
      vpColVector X(4);
      X[0] = p.get_oX(); X[1] = p.get_oY(); X[2] = p.get_oZ(); X[3] = 1;
      double u = 0, v = 0;
      project_to_pixel(camera, c_T_m * X, u, v);
      pixels.emplace_back(u, v);
    }
    return pixels;
  };
  const auto targets = project(q, marker_start_pose());
  vpHomogeneousMatrix shift;
  shift.buildFrom(0.002, 0, 0.001, 0, 0, 0.003);  // about 3 px of image motion
  const vpHomogeneousMatrix moved = shift * marker_start_pose();
  const auto before = project(q, moved);
  std::vector<PointDisplacement> displacements;
  for (std::size_t i = 0; i < before.size(); ++i)
    displacements.push_back({before[i].first - camera.get_u0(), before[i].second - camera.get_v0(), 0.5,
                             targets[i].first - before[i].first, targets[i].second - before[i].second});
  const JointVector dq = image_jacobian_step(model, q, displacements, camera.get_px());
  for (int i = 0; i < kPa10Joints; ++i)
    q[i] += dq[i];
  const auto after = project(q, moved);
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_GT(std::hypot(before[i].first - targets[i].first, before[i].second - targets[i].second), 2.0);
    EXPECT_LT(std::hypot(after[i].first - targets[i].first, after[i].second - targets[i].second), 0.5);
  }
}

TEST(ServoLaw, DampingBoundsTheStepOfASingularJacobian)
{
  // Two identical rows: rank 1; a tiny perturbation makes it nearly singular.
  vpMatrix Z(2, 3, 0.0);
  Z[0][0] = 1; Z[0][1] = 2; Z[0][2] = 3;
  Z[1][0] = 1; Z[1][1] = 2; Z[1][2] = 3 + 1e-9;
  vpColVector du(2);
  du[0] = 1;
  du[1] = -1;
  const vpColVector pure = damped_least_norm_solve(Z, du, 0.0);
  const vpColVector damped = damped_least_norm_solve(Z, du, 0.1);
  EXPECT_GT(pure.frobeniusNorm(), 1e6);
  // The damped gain never exceeds 1 / lambda.
  EXPECT_LE(damped.frobeniusNorm(), du.frobeniusNorm() / 0.1 + 1e-12);
  for (unsigned i = 0; i < damped.size(); ++i)
    EXPECT_TRUE(std::isfinite(damped[i]));
  // Away from singularities damping changes nothing.
  vpMatrix well(2, 3, 0.0);
  well[0][0] = 5; well[1][1] = 4;
  const vpColVector a = damped_least_norm_solve(well, du, 0.1);
  EXPECT_NEAR(a[0], 0.2, 1e-12);
  EXPECT_NEAR(a[1], -0.25, 1e-12);
  EXPECT_NEAR(a[2], 0.0, 1e-12);
}

TEST(ServoLaw, FiniteAndBoundedOnRandomAndSingularConfigurations)
{
  const Pa10Model model = make_pa10_model();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  const double damping = 1.0;
  int singular = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    JointVector q{};
    for (int i = 0; i < kPa10Joints; ++i)
      q[i] = model.limits.position_min[i] + (model.limits.position_max[i] - model.limits.position_min[i]) * unit(rng);
    if (trial % 4 == 0) {  // the PA10's singularities: stretched elbow, aligned wrist axes
      q[3] = 0;
      q[5] = (trial % 8 == 0) ? 0 : q[5];
      ++singular;
    }
    std::vector<PointDisplacement> points(1 + rng() % 3);
    double du_norm2 = 0;
    for (PointDisplacement &p : points) {
      p = {unit(rng) * 1000 - 500, unit(rng) * 760 - 380, 0.05 + 2 * unit(rng), unit(rng) * 200 - 100,
           unit(rng) * 200 - 100};
      du_norm2 += p.du * p.du + p.dv * p.dv;
    }
    const JointVector dq = image_jacobian_step(model, q, points, kF, damping);
    double dq_norm2 = 0;
    for (const double d : dq) {
      ASSERT_TRUE(std::isfinite(d)) << "trial " << trial;
      dq_norm2 += d * d;
    }
    // Every singular value's gain is at most 1 / damping.
    ASSERT_LE(std::sqrt(dq_norm2), std::sqrt(du_norm2) / damping * (1 + 1e-9)) << "trial " << trial;
  }
  std::cout << "checked 10000 random configurations (" << singular
            << " on singularities) with 1-3 random points: every servo step finite, gain <= 1/damping\n";
}

}  // namespace
}  // namespace vservo
