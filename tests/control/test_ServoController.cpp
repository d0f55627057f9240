// SPDX-License-Identifier: GPL-2.0-or-later
// The servo law: the vpServo point-feature task and the servo step built on it, each against an
// independent formulation (the course's pixel formula written out, vpServo's own control law,
// Gauss-Newton steps, the arm's limits at singular postures; exponential convergence is the loop's, in tests/loop).

#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/visual_features/vpFeaturePoint.h>

#include <vservo/control/FreeCamera.h>
#include <vservo/control/FreeCameraModel.h>
#include <vservo/control/ServoController.h>
#include <vservo/control/TargetPrediction.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/sim/Scene.h>

#include "support/Pa10At.h"

namespace vservo {
namespace {

constexpr double kF = 823.0;

// Points of a plate 0.5 m in front of `world_T_camera`, `spread` metres apart, in the world.
std::vector<vpPoint> points_ahead(const vpHomogeneousMatrix &world_T_camera, int count, double spread = 0.1)
{
  const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::vector<vpPoint> points;
  for (int i = 0; i < count; ++i) {
    const vpColVector in_camera({0.02 + spread / 2 * corners[i][0], -0.01 + spread / 2 * corners[i][1],
                                 0.5 + 0.02 * i, 1.0});
    const vpColVector w = world_T_camera * in_camera;
    points.emplace_back(w[0], w[1], w[2]);
  }
  return points;
}

// The same points' features as seen from the camera displaced by `screw` (camera frame).
std::vector<vpFeaturePoint> seen_from(const std::vector<vpPoint> &points, const vpHomogeneousMatrix &world_T_camera,
                                      const vpColVector &screw)
{
  return project_points(points, world_T_camera * vpExponentialMap::direct(screw, 1.0));
}

double norm(const vpColVector &v) { return v.frobeniusNorm(); }

// The course's formula, written out in pixels: J_image for each point at (u, v) relative to the
// principal point with depth z, stacked, times the camera-frame arm Jacobian; dq = Z^+ du.
vpColVector course_joint_step(const JointVector &q, const std::vector<vpFeaturePoint> &current,
                              const std::vector<vpFeaturePoint> &desired, double z)
{
  vpMatrix J_image(static_cast<unsigned int>(2 * current.size()), 6);
  vpColVector du(J_image.getRows());
  for (unsigned int i = 0; i < current.size(); ++i) {
    const double u = kF * current[i].get_x(), v = kF * current[i].get_y();
    const double row_u[6] = {-kF / z, 0, u / z, u * v / kF, -(kF * kF + u * u) / kF, v};
    const double row_v[6] = {0, -kF / z, v / z, (kF * kF + v * v) / kF, -u * v / kF, -u};
    for (unsigned int c = 0; c < 6; ++c) {
      J_image[2 * i][c] = row_u[c];
      J_image[2 * i + 1][c] = row_v[c];
    }
    du[2 * i] = kF * (desired[i].get_x() - current[i].get_x());
    du[2 * i + 1] = kF * (desired[i].get_y() - current[i].get_y());
  }
  const vpMatrix J_arm = camera_jacobian_camera(make_pa10_model(), q);
  const vpMatrix Z = J_image * J_arm;
  if (Z.getRows() <= Z.getCols())
    return Z.t() * (Z * Z.t()).inverseByLU() * du;  // Z^+ of a full-row-rank Z, written out
  // 4 points: Z (8 x 7) has rank 6, and Z^+ = J_arm^+ J_image^+ since J_image (8 x 6) has full
  // column rank and J_arm (6 x 7) full row rank.
  return J_arm.t() * (J_arm * J_arm.t()).inverseByLU() * (J_image.t() * J_image).inverseByLU() * J_image.t() * du;
}

std::vector<vpFeaturePoint> with_depth(std::vector<vpFeaturePoint> features, double z)
{
  for (vpFeaturePoint &f : features)
    f.set_Z(z);
  return features;
}

ServoStepOptions one_classical_step()
{
  ServoStepOptions options;
  options.iterations = 1;
  options.gain = 1;
  options.damping = 0;
  options.joint_limit_avoidance = false;
  return options;
}

TEST(ServoLaw, OneStepEqualsTheCoursePseudoInverseFormula)
{
  const Pa10At arm;
  for (int n = 1; n <= 4; ++n) {
    const std::vector<vpPoint> points = points_ahead(arm.camera_pose(), n);
    const std::vector<vpFeaturePoint> current = with_depth(project_points(points, arm.camera_pose()), 0.5);
    // Desired: the view after a small camera motion, so that no limit binds over 1 s.
    const std::vector<vpFeaturePoint> desired =
        with_depth(seen_from(points, arm.camera_pose(), vpColVector({0.004, -0.003, 0.005, 0.01, -0.008, 0.012})), 0.5);
    ServoController controller(desired, arm.servo_type(), one_classical_step());
    const ServoStep step = controller.step(arm.model, arm.state, world_points(current, arm.camera_pose()), 1.0);
    EXPECT_FALSE(step.limited) << n << " points";
    const vpColVector expected = course_joint_step(arm.q, current, desired, 0.5);
    for (unsigned int i = 0; i < kPa10Joints; ++i)
      EXPECT_NEAR(step.velocity[i], expected[i], 1e-9) << n << " points, joint " << i + 1;
  }
}

TEST(ServoLaw, EqualsViSPsOwnControlLawWhereNoLimitOrDampingActs)
{
  const Pa10At arm;
  const FreeCameraModel camera;
  const std::vector<vpPoint> points = points_ahead(arm.camera_pose(), 4);
  const std::vector<vpFeaturePoint> current = project_points(points, arm.camera_pose());
  const std::vector<vpFeaturePoint> desired =
      seen_from(points, arm.camera_pose(), vpColVector({-0.003, 0.002, 0.004, -0.006, 0.01, 0.02}));
  const std::pair<const RobotModel *, RobotState> robots[] = {
      {&arm.model, arm.state}, {&camera, camera.state_at(free_camera_configuration(arm.camera_pose()))}};
  for (const auto &[model, state] : robots) {
    PointServoTask task(desired, model->servo_type());
    const vpColVector visp = task.update(current, state.cVe, state.eJe);  // -(L cVe eJe)^+ e, lambda 1
    ServoController controller(desired, model->servo_type(), one_classical_step());
    const ServoStep step = controller.step(*model, state, world_points(current, state.world_T_camera), 1.0);
    ASSERT_EQ(step.velocity.size(), visp.size());
    for (unsigned int i = 0; i < visp.size(); ++i)
      EXPECT_NEAR(step.velocity[i], visp[i], 1e-9) << model->dof() << " dof, component " << i + 1;
  }
}

TEST(ServoLaw, ArmTaskJacobianIsTheInteractionMatrixTimesTheCameraJacobian)
{
  const Pa10At arm(JointVector{0.3, -0.4, 0.2, 1.5, -0.3, 0.6, 0.1});
  const std::vector<vpPoint> points = points_ahead(arm.camera_pose(), 3);
  const std::vector<vpFeaturePoint> current = project_points(points, arm.camera_pose());
  PointServoTask task(current, arm.servo_type());
  task.update(current, arm.state.cVe, arm.state.eJe);
  vpMatrix L;
  for (const vpFeaturePoint &f : current)
    L.stack(vpFeaturePoint(f).interaction());
  const vpMatrix expected = L * camera_jacobian_camera(arm.model.model(), arm.q);
  const vpMatrix J = task.task_jacobian();
  for (unsigned int r = 0; r < J.getRows(); ++r)
    for (unsigned int c = 0; c < J.getCols(); ++c)
      EXPECT_NEAR(J[r][c], expected[r][c], 1e-12) << r << "," << c;
}

// Gauss-Newton iterations of the task on the model: with the true depths, one step with gain
// 1 lands on the desired features even from a displacement of tens of pixels.
TEST(ServoLaw, IteratedStepRemovesALargeErrorExactly)
{
  const vpHomogeneousMatrix start = Pa10At().camera_pose();
  const std::vector<vpPoint> points = points_ahead(start, 4);
  const std::vector<vpFeaturePoint> desired = project_points(points, start);
  const FreeCameraModel model;
  const RobotState camera =
      model.state_at(free_camera_configuration(start * vpExponentialMap::direct(vpColVector({0.03, -0.02, 0.04, 0.05, -0.04, 0.1}), 1.0)));
  ServoStepOptions options = one_classical_step();
  PointServoTask error_of(desired, model.servo_type());
  error_of.update(project_points(points, camera.world_T_camera), camera.cVe, camera.eJe);
  ASSERT_GT(kF * error_of.error().getMaxValue(), 20.0) << "tens of pixels";
  for (const int iterations : {1, 3}) {
    options.iterations = iterations;
    ServoController controller(desired, model.servo_type(), options);
    FreeCamera moved(camera.world_T_camera);
    moved.setVelocity(vpRobot::CAMERA_FRAME, controller.step(model, camera, points, 0.05).velocity, 0.05);
    const RobotState after = model.state_at(moved.getPosition());
    error_of.update(project_points(points, after.world_T_camera), after.cVe, after.eJe);
    const double left_px = kF * norm(error_of.error());
    if (iterations == 1)
      EXPECT_GT(left_px, 0.1) << "one linear step leaves a second-order error";
    else
      EXPECT_LT(left_px, 1e-4) << "each evaluation cuts the error by orders of magnitude";
  }
}

void expect_within_limits(const Pa10At &arm, const ServoStep &step, double duration, const std::string &what)
{
  const RobotLimits &limits = arm.limits();
  for (unsigned int i = 0; i < kPa10Joints; ++i) {
    ASSERT_TRUE(std::isfinite(step.velocity[i])) << what << " joint " << i + 1;
    EXPECT_LE(std::abs(step.velocity[i]), limits.velocity_max[i] * (1 + 1e-9)) << what << " joint " << i + 1;
    const double next = arm.q[i] + step.velocity[i] * duration;
    EXPECT_GE(next, limits.position_min[i] - 1e-12) << what << " joint " << i + 1;
    EXPECT_LE(next, limits.position_max[i] + 1e-12) << what << " joint " << i + 1;
  }
}

// The colour marker's p1..p4 at the start (the loop's first frame): three corners of the square
// lie on the circle through all four, and the camera is near the cylinder on that circle where
// the 3-point interaction matrix is singular. The fourth point lifts the weakest direction.
TEST(ServoLaw, FourPointsLiftTheThreePointTasksWeakestDirectionAtTheStart)
{
  const Pa10At arm;
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
  std::vector<vpPoint> corners;
  for (const cv::Point2d &a : artwork.reference_points) {
    const vpColVector on_plate = plate_point(plate, a);
    const vpColVector w = marker_start_pose() * vpColVector({on_plate[0], on_plate[1], on_plate[2], 1.0});
    corners.emplace_back(w[0], w[1], w[2]);
  }
  const auto weakest_px_per_rad = [&](const std::vector<vpPoint> &points) {
    const std::vector<vpFeaturePoint> features = project_points(points, arm.camera_pose());
    PointServoTask task(features, arm.servo_type());
    task.update(features, arm.state.cVe, arm.state.eJe);
    vpMatrix Jt = task.task_jacobian().t();
    vpColVector s;
    vpMatrix V;
    Jt.svd(s, V);
    double smallest = s.getMaxValue();
    for (unsigned int i = 0; i < s.size(); ++i)
      if (s[i] > 1e-9 * s.getMaxValue())
        smallest = std::min(smallest, s[i]);
    return kF * smallest;
  };
  const double three = weakest_px_per_rad({corners[0], corners[1], corners[3]});
  const double four = weakest_px_per_rad(corners);
  EXPECT_LT(three, 2.0);
  EXPECT_GT(four, 4 * three);
  std::cout << "checked the weakest direction of the colour marker's task at q0: p1, p2, p4 " << three
            << " px/rad, p1..p4 " << four << " px/rad\n";
}

// q2 = q4 = q6 = 0: the arm stretched out, joints 1, 3, 5 and 7 on one line.
TEST(ServoLaw, StepAtTheSingularPostureIsFiniteAndWithinTheLimits)
{
  const Pa10At arm(JointVector{0, 0, 0, 0, 0, 0, 0});
  const std::vector<vpPoint> points = points_ahead(arm.camera_pose(), 4);
  for (const double shift : {0.001, 0.05}) {
    const std::vector<vpFeaturePoint> desired =
        seen_from(points, arm.camera_pose(), vpColVector({shift, -shift, shift, shift, shift, -2 * shift}));
    ServoController controller(desired, arm.servo_type(), ServoStepOptions{});
    const ServoStep step = controller.step(arm.model, arm.state, points, 0.047);
    expect_within_limits(arm, step, 0.047, "shift " + std::to_string(shift));
    EXPECT_GT(norm(step.velocity), 0) << "the step must still move toward the target";
  }
}

TEST(ServoLaw, FiniteAndBoundedOnRandomAndSingularConfigurations)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  const RobotLimits joint = make_pa10_model().limits;
  int checked = 0, limited = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    JointVector q{};
    for (int i = 0; i < kPa10Joints; ++i)
      q[i] = trial % 4 == 0 && i % 2 == 1 ? 0.0 : 0.95 * joint.position_max[i] * unit(rng);  // every 4th singular
    const Pa10At arm(q);
    const std::vector<vpPoint> points = points_ahead(arm.camera_pose(), 1 + trial % 4, 0.02 + 0.2 * std::abs(unit(rng)));
    vpColVector screw(6);
    for (unsigned int c = 0; c < 6; ++c)
      screw[c] = 0.1 * unit(rng);
    ServoController controller(seen_from(points, arm.camera_pose(), screw), arm.servo_type(), ServoStepOptions{});
    const double duration = 0.01 + 0.2 * std::abs(unit(rng));
    const ServoStep step = controller.step(arm.model, arm.state, points, duration);
    expect_within_limits(arm, step, duration, "trial " + std::to_string(trial));
    limited += step.limited ? 1 : 0;
    ++checked;
  }
  EXPECT_GT(limited, checked / 10) << "the trials should often press the limits";
  std::cout << "checked " << checked << " servo steps at random and singular PA10 postures (" << limited
            << " shaped by a limit): finite and within the velocity limits\n";
}

}  // namespace
}  // namespace vservo
