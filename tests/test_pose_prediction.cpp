// The parts of `--predict pose` against independent truth: the marker pose from exact
// projections, the constant-velocity extrapolation on a constant twist, and the inverse
// kinematics step against the forward kinematics.

#include <cmath>

#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>

#include "robot/CameraPoseStep.h"
#include "robot/Pa10Kinematics.h"
#include "robot/Pa10Model.h"
#include "sim/MarkerPose.h"
#include "sim/MarkerTextures.h"
#include "sim/PlateGeometry.h"
#include "sim/Scene.h"

namespace vservo {
namespace {

double translation_distance(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  return (a.getTranslationVector() - b.getTranslationVector()).frobeniusNorm();
}

double rotation_angle(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  const vpThetaUVector tu((a.inverse() * b).getRotationMatrix());
  return std::sqrt(tu[0] * tu[0] + tu[1] * tu[1] + tu[2] * tu[2]);
}

TEST(MarkerPose, RecoversThePoseFromExactProjections)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
  // Fronto-parallel at 0.5 m, and tilted 35 degrees and turned, off-centre.
  for (const vpHomogeneousMatrix &camera_T_marker :
       {vpHomogeneousMatrix(0, 0, 0.5, M_PI, 0, 0), vpHomogeneousMatrix(0.04, -0.03, 0.6, 0.61, 0.2, 0.9)}) {
    MarkerDetection detection;
    detection.found = true;
    for (const cv::Point2d &a : artwork.reference_points) {
      cv::Point2d pixel;
      ASSERT_TRUE(project_plate_point(scene_camera(), camera_T_marker, plate_point(plate, a), pixel));
      detection.points.emplace_back(pixel.y, pixel.x);
    }
    const auto estimate = marker_pose_from_detection(detection, artwork, plate, scene_camera());
    ASSERT_TRUE(estimate.has_value());
    EXPECT_LT(translation_distance(*estimate, camera_T_marker), 1e-6);
    EXPECT_LT(rotation_angle(*estimate, camera_T_marker), 1e-6);
  }
  EXPECT_FALSE(marker_pose_from_detection(MarkerDetection::not_found(), artwork, plate, scene_camera()).has_value());
}

TEST(MarkerPose, ExtrapolatesAConstantVelocityExactly)
{
  // Constant translational velocity and a constant rotation rate about a fixed world axis.
  const vpHomogeneousMatrix start(0.2, -0.8, 1.6, 0.3, -0.2, 0.1);
  const vpTranslationVector velocity(0.01, -0.02, 0.015);
  const vpRotationMatrix turn(vpThetaUVector(0.02, 0.03, -0.01));
  const auto pose = [&](int k) {
    vpRotationMatrix R = start.getRotationMatrix();
    for (int i = 0; i < k; ++i)
      R = turn * R;
    return vpHomogeneousMatrix(start.getTranslationVector() + velocity * k, R);
  };
  const vpHomogeneousMatrix next = extrapolate_constant_velocity(pose(3), pose(4));
  EXPECT_LT(translation_distance(next, pose(5)), 1e-12);
  EXPECT_LT(rotation_angle(next, pose(5)), 1e-12);
}

TEST(CameraPoseStep, ReachesAPoseTheArmCanReach)
{
  const Pa10Model model = make_pa10_model();
  const JointVector q = pa10_start_configuration();
  JointVector moved = q;
  const JointVector offset{0.05, -0.04, 0.08, 0.06, -0.07, 0.05, 0.1};
  for (int i = 0; i < kPa10Joints; ++i)
    moved[i] += offset[i];
  const vpHomogeneousMatrix wanted = world_T_camera(model, moved);
  CameraPoseStepOptions options;
  options.iterations = 1;
  const auto [one_t, one_r] = camera_pose_error(model, q, wanted);
  JointVector after_one = q;
  const JointVector first = joint_step_to_camera_pose(model, q, wanted, options);
  for (int i = 0; i < kPa10Joints; ++i)
    after_one[i] += first[i];
  const auto [first_t, first_r] = camera_pose_error(model, after_one, wanted);
  EXPECT_LT(first_t, 0.1 * one_t);  // one Gauss-Newton iteration: first order only
  options.iterations = 3;
  const JointVector step = joint_step_to_camera_pose(model, q, wanted, options);
  JointVector reached = q;
  for (int i = 0; i < kPa10Joints; ++i)
    reached[i] += step[i];
  const auto [t, r] = camera_pose_error(model, reached, wanted);
  EXPECT_LT(t, 1e-7) << "metres";
  EXPECT_LT(r, 1e-7) << "radians";
  EXPECT_THROW(joint_step_to_camera_pose(model, q, wanted, CameraPoseStepOptions{0, {}, 1e-3}), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
