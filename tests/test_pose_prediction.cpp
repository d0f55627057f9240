// The marker pose that `--depth pose` uses, against independent truth: the pose from exact
// projections.

#include <cmath>

#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>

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

}  // namespace
}  // namespace vservo
