// SPDX-License-Identifier: GPL-2.0-or-later
// The marker pose that `--depth pose` uses, against independent truth: the pose from exact
// projections, and from the points a distorted camera sees.

#include <cmath>
#include <utility>

#include <gtest/gtest.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpThetaUVector.h>

#include "support/DistortedCameraFile.h"
#include "support/ScratchDirectory.h"
#include <vservo/camera/CameraParameterFile.h>
#include <vservo/features/MarkerPose.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/synth/SyntheticView.h>

namespace vservo {
namespace {

using test::camera_file;

double translation_distance(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  return (a.getTranslationVector() - b.getTranslationVector()).frobeniusNorm();
}

double rotation_angle(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  const vpThetaUVector tu((a.inverse() * b).getRotationMatrix());
  return std::sqrt(tu[0] * tu[0] + tu[1] * tu[1] + tu[2] * tu[2]);
}

// The detection a perfect detector gives: the artwork's reference points projected exactly.
void detect_exactly(const MarkerArtwork &artwork, const Plate &plate, const vpHomogeneousMatrix &camera_T_marker,
                    MarkerDetection &detection)
{
  detection.found = true;
  for (const cv::Point2d &a : artwork.reference_points) {
    cv::Point2d pixel;
    ASSERT_TRUE(project_plate_point(course_camera().parameters, camera_T_marker, plate_point(plate, a), pixel));
    detection.points.emplace_back(pixel.y, pixel.x);
  }
}

TEST(MarkerPose, RecoversThePoseFromExactProjections)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
  // Fronto-parallel at 0.5 m, and tilted 35 degrees and turned, off-centre.
  for (const vpHomogeneousMatrix &camera_T_marker :
       {vpHomogeneousMatrix(0, 0, 0.5, M_PI, 0, 0), vpHomogeneousMatrix(0.04, -0.03, 0.6, 0.61, 0.2, 0.9)}) {
    MarkerDetection detection;
    ASSERT_NO_FATAL_FAILURE(detect_exactly(artwork, plate, camera_T_marker, detection));
    const auto estimate = marker_pose_from_detection(detection, artwork, plate, course_camera().parameters);
    ASSERT_TRUE(estimate.has_value());
    EXPECT_LT(translation_distance(*estimate, camera_T_marker), 1e-6);
    EXPECT_LT(rotation_angle(*estimate, camera_T_marker), 1e-6);
  }
  EXPECT_FALSE(marker_pose_from_detection(MarkerDetection::not_found(), artwork, plate, course_camera().parameters).has_value());
}

// The thin-line marker as the loop's first frame shows it: exactly face-on, its corners an
// axis-aligned rectangle to 1e-6 px. OpenCV 4.6's IPPE fails on that view (rotation vectors of
// 1e8 rad, refined to a pose tilted by 5 degrees, 2.3 px off); the estimate must still be exact.
TEST(MarkerPose, RecoversAnExactlyFaceOnSquareView)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::thinline);
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
  MarkerDetection detection;
  detection.found = true;
  for (const auto &[u, v] : {std::pair<double, double>{656.897824, 602.962400}, {367.102163, 602.962400},
                             {367.102163, 313.201406}, {656.897824, 313.201406}})
    detection.points.emplace_back(v, u);
  const auto estimate = marker_pose_from_detection(detection, artwork, plate, course_camera().parameters);
  ASSERT_TRUE(estimate.has_value());
  const vpHomogeneousMatrix face_on(0, 0, 0, 0, M_PI, 0);
  EXPECT_LT(rotation_angle(*estimate, vpHomogeneousMatrix(estimate->getTranslationVector(), face_on.getRotationMatrix())),
            1e-3);
}

// With an expected pose the estimate is refined from it, unless that ends worse than the
// solvers' own best: a wrong guess does not pull the pose off.
TEST(MarkerPose, StartsNearTheExpectedPoseButNeverEndsWorse)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()))};
  const vpHomogeneousMatrix camera_T_marker(0.04, -0.03, 0.6, 0.61, 0.2, 0.9);
  MarkerDetection detection;
  ASSERT_NO_FATAL_FAILURE(detect_exactly(artwork, plate, camera_T_marker, detection));
  for (const vpHomogeneousMatrix &guess : {camera_T_marker, camera_T_marker * vpHomogeneousMatrix(0.1, 0, 0.2, 1.2, -0.8, 2.0)}) {
    const auto estimate = marker_pose_from_detection(detection, artwork, plate, course_camera().parameters, guess);
    ASSERT_TRUE(estimate.has_value());
    EXPECT_LT(translation_distance(*estimate, camera_T_marker), 1e-6);
    EXPECT_LT(rotation_angle(*estimate, camera_T_marker), 1e-6);
  }
}

TEST(UndistortedPoints, TheMarkerPoseComesBackFromDistortedPoints)
{
  const test::ScratchDirectory dir;
  const vpCameraParameters distorted = load_camera_parameters(camera_file(dir, "pose.xml")).camera;
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const Plate plate{cv::Size(kArtworkSizePx, kArtworkSizePx)};
  const vpHomogeneousMatrix truth = camera_T_marker(MarkerView{{430, 330}, 0.6, 25, 15, -10}, course_camera().parameters);
  // The points where the distorted camera sees the plate's reference points (ViSP's kud model).
  MarkerDetection detection;
  detection.found = true;
  for (const cv::Point2d &a : artwork.reference_points) {
    const vpColVector on_plate = plate_point(plate, a);
    vpColVector homogeneous(4, 1.0);
    for (unsigned k = 0; k < 3; ++k)
      homogeneous[k] = on_plate[k];
    const vpColVector p = truth * homogeneous;
    vpImagePoint ip;
    vpMeterPixelConversion::convertPoint(distorted, p[0] / p[2], p[1] / p[2], ip);
    detection.points.push_back(ip);
  }
  // kud and kdu are each other's inverse only approximately: a fraction of a millimetre is left.
  const auto pose = marker_pose_from_detection(detection, artwork, plate, distorted);
  ASSERT_TRUE(pose);
  EXPECT_LT((pose->getTranslationVector() - truth.getTranslationVector()).frobeniusNorm(), 0.0005);
  const auto ignoring = marker_pose_from_detection(detection, artwork, plate, course_camera().parameters);
  ASSERT_TRUE(ignoring);
  EXPECT_GT((ignoring->getTranslationVector() - truth.getTranslationVector()).frobeniusNorm(), 0.005);
}

}  // namespace
}  // namespace vservo
