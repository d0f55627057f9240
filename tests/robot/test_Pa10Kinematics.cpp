// SPDX-License-Identifier: GPL-2.0-or-later
// PA10 forward kinematics, DH equivalence and the geometric Jacobian.

#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>

#include <vservo/robot/DhTable.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/camera/CameraProjection.h>
#include <vservo/sim/Scene.h>

namespace vservo {
namespace {

JointVector random_configuration(std::mt19937 &rng, const RobotLimits &limits)
{
  JointVector q{};
  for (int i = 0; i < kPa10Joints; ++i)
    q[i] = std::uniform_real_distribution<double>(limits.position_min[i], limits.position_max[i])(rng);
  return q;
}

TEST(Pa10Kinematics, CameraAtStartConfigurationMatchesCheckValues)
{
  const vpHomogeneousMatrix camera = world_T_camera(make_pa10_model(), pa10_start_configuration());
  EXPECT_NEAR(camera[0][3], 0.0, 1e-6);
  EXPECT_NEAR(camera[1][3], -0.319048, 1e-6);
  EXPECT_NEAR(camera[2][3], 1.693589, 1e-6);
  // Optical axis along world -y (q2 + q4 + q6 = 1.57, so to within 1e-3 rad).
  EXPECT_NEAR(camera[0][2], 0.0, 1e-3);
  EXPECT_NEAR(camera[1][2], -1.0, 1e-6);
  EXPECT_NEAR(camera[2][2], 0.0, 1e-3);
}

TEST(Pa10Kinematics, MarkerStartsHalfAMetreAheadAndProjectsToItsCheckPixel)
{
  const vpHomogeneousMatrix camera_T_marker =
      world_T_camera(make_pa10_model(), pa10_start_configuration()).inverse() * marker_start_pose();
  EXPECT_NEAR(camera_T_marker[2][3], 0.5, 1e-3);
  double u = 0, v = 0;
  vpColVector origin(4, 0.0);
  origin[3] = 1;
  ASSERT_TRUE(project_to_pixel(course_camera().parameters, camera_T_marker * origin, u, v));
  EXPECT_NEAR(u, 563.86, 0.05);
  EXPECT_NEAR(v, 458.06, 0.05);
}

TEST(Pa10Kinematics, DhTableAgreesWithTheChainEverywhere)
{
  const Pa10Model model = make_pa10_model();
  const DhModel dh = make_pa10_dh_model();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q = random_configuration(rng, model.limits);
    const vpHomogeneousMatrix chain = forward_kinematics(model, q).base_T_tool;
    const vpHomogeneousMatrix table = dh_base_T_tool(dh, q);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        ASSERT_NEAR(chain[r][c], table[r][c], 1e-12) << "trial " << trial << " element " << r << "," << c;
  }
}

// Finite differences of the forward kinematics: the linear part from the camera origin,
// the angular part from the rotation increment R(q + h e_i) R(q)^T.
vpMatrix numeric_jacobian(const Pa10Model &model, const JointVector &q, double h)
{
  vpMatrix J(6, kPa10Joints);
  for (int i = 0; i < kPa10Joints; ++i) {
    JointVector plus = q, minus = q;
    plus[i] += h;
    minus[i] -= h;
    const vpHomogeneousMatrix a = forward_kinematics(model, plus).base_T_camera;
    const vpHomogeneousMatrix b = forward_kinematics(model, minus).base_T_camera;
    const vpThetaUVector rotation(vpRotationMatrix(a.getRotationMatrix() * b.getRotationMatrix().t()));
    for (int r = 0; r < 3; ++r) {
      J[r][i] = (a[r][3] - b[r][3]) / (2 * h);
      J[r + 3][i] = rotation[r] / (2 * h);
    }
  }
  return J;
}

TEST(Pa10Kinematics, JacobianMatchesFiniteDifferences)
{
  const Pa10Model model = make_pa10_model();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = trial == 0 ? pa10_start_configuration() : random_configuration(rng, model.limits);
    const vpMatrix analytic = camera_jacobian_base(model, q);
    const vpMatrix numeric = numeric_jacobian(model, q, 1e-6);
    for (unsigned r = 0; r < 6; ++r)
      for (unsigned c = 0; c < kPa10Joints; ++c)
        ASSERT_NEAR(analytic[r][c], numeric[r][c], 1e-6) << "trial " << trial << " element " << r << "," << c;
  }
}

TEST(Pa10Kinematics, CameraFrameJacobianIsTheBaseJacobianRotatedIntoTheCamera)
{
  const Pa10Model model = make_pa10_model();
  const JointVector q = pa10_start_configuration();
  const vpMatrix in_camera = camera_jacobian_camera(model, q);
  const vpMatrix in_base = camera_jacobian_base(model, q);
  const vpRotationMatrix R = forward_kinematics(model, q).base_T_camera.getRotationMatrix();
  for (unsigned c = 0; c < kPa10Joints; ++c) {
    for (int block = 0; block < 2; ++block) {
      vpColVector base_part(3), camera_part(3);
      for (int r = 0; r < 3; ++r) {
        base_part[r] = in_base[3 * block + r][c];
        camera_part[r] = in_camera[3 * block + r][c];
      }
      const vpColVector back = static_cast<vpMatrix>(R) * camera_part;
      for (int r = 0; r < 3; ++r)
        EXPECT_NEAR(back[r], base_part[r], 1e-12);
    }
  }
}

}  // namespace
}  // namespace vservo
