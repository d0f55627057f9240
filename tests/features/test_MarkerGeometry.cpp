// SPDX-License-Identifier: GPL-2.0-or-later
// Every marker is defined once (src/features): the artwork the project draws from that
// definition, rendered and detected, gives back the defined reference points. Each detected
// point must be the defined one projected through the plate pose and the camera, by an exact
// pinhole projection computed here, to 0.05 px: the plate fronto-parallel at 0.5 m, turned in
// its plane by a few angles that are not multiples of 90 degrees.

#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>

#include <vservo/camera/CameraModel.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerGeometry.h>
#include <vservo/features/MarkerKind.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/Scene.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {
namespace {

constexpr double kDistanceM = 0.5;
constexpr double kPlateSideM = 0.25;

// The plate 0.5 m straight ahead, fronto-parallel: turned by 180 degrees about the camera's x
// axis, so its frame's +y (the picture's top) points up the image and its +z at the camera,
// then by `roll` about the optical axis. Square to the image axes (roll 0), every sample along
// an edge would have the same sub-pixel phase and the AprilTag library's edge refinement, which
// reads whole pixels, would keep that phase's error (0.3 px); turned, the phases vary and it
// averages out.
vpHomogeneousMatrix camera_T_plate(double roll)
{
  return vpHomogeneousMatrix(vpTranslationVector(0, 0, kDistanceM), vpThetaUVector(0, 0, roll)) *
         vpHomogeneousMatrix(vpTranslationVector(0, 0, 0), vpThetaUVector(M_PI, 0, 0));
}

// Artwork point -> image pixel, written out: the W x H artwork's pixels cover the 0.25 m
// plate, (-0.5, -0.5) its top-left corner at (-0.125, +0.125) m; turned over, the plate point
// (x, y, 0) is (x, -y, 0) in the camera's axes, then turned by `roll` about the optical axis and
// 0.5 m ahead; then the pinhole.
cv::Point2d exact_pixel(const vpCameraParameters &camera, const cv::Size &artwork, const cv::Point2d &a, double roll)
{
  const double x = (a.x + 0.5) / artwork.width * kPlateSideM - kPlateSideM / 2;
  const double y = kPlateSideM / 2 - (a.y + 0.5) / artwork.height * kPlateSideM;
  const double cx = std::cos(roll) * x + std::sin(roll) * y, cy = std::sin(roll) * x - std::cos(roll) * y;
  return {camera.get_u0() + camera.get_px() * cx / kDistanceM, camera.get_v0() + camera.get_py() * cy / kDistanceM};
}

std::string offset(const cv::Point2d &seen, const cv::Point2d &exact)
{
  std::ostringstream s;
  s << "detected at " << seen << ", exact " << exact << ", off by " << seen - exact;
  return s.str();
}

// One marker seen at one roll: every reference point and the centre at the exact projection.
void expect_detected_where_defined(const std::string &name, double roll_deg)
{
  const CameraModel camera = course_camera();
  const double roll = roll_deg * M_PI / 180;
  const vpHomogeneousMatrix world_T_marker = marker_start_pose();
  const vpHomogeneousMatrix world_T_camera = world_T_marker * camera_T_plate(roll).inverse();
  const MarkerArtwork artwork = make_marker_artwork(parse_marker_kind(name));
  const cv::Size size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight()));
  SceneRenderer renderer(camera, artwork.image, draw_default_background());
  const MarkerDetection found = make_detector(name)->detect(renderer.render_bgr(world_T_camera, world_T_marker));
  ASSERT_TRUE(found.found) << name << " at roll " << roll_deg;
  ASSERT_EQ(found.points.size(), artwork.reference_points.size()) << name;
  for (std::size_t k = 0; k < found.points.size(); ++k) {
    const cv::Point2d seen(found.points[k].get_u(), found.points[k].get_v());
    const cv::Point2d exact = exact_pixel(camera.parameters, size, artwork.reference_points[k], roll);
    EXPECT_LT(cv::norm(seen - exact), 0.05) << name << " p" << k + 1 << " at roll " << roll_deg << ": "
                                            << offset(seen, exact);
  }
  const cv::Point2d centre(found.center.get_u(), found.center.get_v());
  const cv::Point2d exact_centre = exact_pixel(camera.parameters, size, artwork.center, roll);
  EXPECT_LT(cv::norm(centre - exact_centre), 0.05) << name << " c at roll " << roll_deg << ": "
                                                   << offset(centre, exact_centre);
}

TEST(MarkerGeometry, EveryMarkerIsDetectedWhereItsDefinitionSays)
{
  for (const double roll_deg : {7.0, -23.0, 41.0})
    for (const std::string &name : marker_kind_names())
      expect_detected_where_defined(name, roll_deg);
}

}  // namespace
}  // namespace vservo
