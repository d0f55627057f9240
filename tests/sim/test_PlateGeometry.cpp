// SPDX-License-Identifier: GPL-2.0-or-later
// The plate's geometry: its homography agrees with projecting its points, and the artwork's
// centre is the marker's origin.

#include <gtest/gtest.h>

#include "support/StartCameraViews.h"
#include <vservo/camera/CameraModel.h>
#include <vservo/core/Homography.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/sim/Scene.h>

namespace vservo {
namespace {

using test::start_camera;
using test::test_marker_poses;

TEST(PlateGeometry, HomographyAgreesWithPointProjection)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  const Plate plate{cv::Size(250, 250), kMarkerPlateSizeM, kMarkerPlateSizeM};
  const vpHomogeneousMatrix camera_T_world = start_camera().inverse();
  for (const vpHomogeneousMatrix &marker : test_marker_poses()) {
    const cv::Matx33d H = artwork_to_image(course_camera().parameters, camera_T_world * marker, plate);
    for (const cv::Point2d &a : artwork.reference_points) {
      cv::Point2d projected;
      ASSERT_TRUE(project_plate_point(course_camera().parameters, camera_T_world * marker, plate_point(plate, a), projected));
      const cv::Point2d through_h = apply_homography(H, a);
      EXPECT_NEAR(projected.x, through_h.x, 1e-9);
      EXPECT_NEAR(projected.y, through_h.y, 1e-9);
    }
  }
}

TEST(PlateGeometry, ArtworkCentreIsMarkerOrigin)
{
  // Artwork (124.5, 124.5) is the middle of a 250 px artwork whose pixels span -0.5..249.5.
  const Plate plate{cv::Size(250, 250), kMarkerPlateSizeM, kMarkerPlateSizeM};
  const vpColVector centre = plate_point(plate, {124.5, 124.5});
  EXPECT_NEAR(centre[0], 0.0, 1e-15);
  EXPECT_NEAR(centre[1], 0.0, 1e-15);
  const vpColVector corner = plate_point(plate, {-0.5, -0.5});
  // The picture's top-left corner is at (-x, +y): see Plate.
  EXPECT_NEAR(corner[0], -0.125, 1e-15);
  EXPECT_NEAR(corner[1], 0.125, 1e-15);
  // At q0 the marker origin projects to (563.86, 458.06), the check value of the RoVi1 course's brief.
  cv::Point2d origin;
  ASSERT_TRUE(project_plate_point(course_camera().parameters, start_camera().inverse() * marker_start_pose(), centre, origin));
  EXPECT_NEAR(origin.x, 563.86, 0.01);
  EXPECT_NEAR(origin.y, 458.06, 0.01);
}

}  // namespace
}  // namespace vservo
