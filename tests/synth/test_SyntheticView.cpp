// SPDX-License-Identifier: GPL-2.0-or-later
// A synthetic view's ground truth: the exact projection of the reference points, a clockwise
// roll and an upright nominal view.

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/camera/CameraModel.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/synth/SyntheticView.h>

namespace vservo {
namespace {

TEST(SyntheticView, GroundTruthIsTheExactProjectionOfTheReferencePoints)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::thickline);
  const Plate plate{cv::Size(250, 250), kMarkerPlateSizeM, kMarkerPlateSizeM};
  MarkerView view;
  view.centre_px = {430, 300};
  view.distance_m = 0.8;
  view.roll_deg = 130;
  view.tilt_x_deg = 50;
  view.tilt_y_deg = -35;
  const vpHomogeneousMatrix cMp = camera_T_marker(view, course_camera().parameters);
  const GroundTruthFrame truth = exact_ground_truth("f.png", artwork, course_camera(), cMp);
  ASSERT_TRUE(truth.geometry);
  EXPECT_TRUE(truth.visible);
  EXPECT_TRUE(truth.trusted);
  for (int k = 0; k < 4; ++k) {
    // Independent of H: the 3-D point transformed and projected by the pinhole model.
    cv::Point2d projected;
    ASSERT_TRUE(project_plate_point(course_camera().parameters, cMp, plate_point(plate, artwork.reference_points[k]), projected));
    EXPECT_LT(cv::norm(projected - truth.geometry->points[k]), 1e-9) << "p" << k + 1;
  }
  // The view's centre is where the plate's centre projects.
  cv::Point2d centre;
  ASSERT_TRUE(project_plate_point(course_camera().parameters, cMp, plate_point(plate, {124.5, 124.5}), centre));
  EXPECT_LT(cv::norm(centre - view.centre_px), 1e-9);
}

TEST(SyntheticView, ClockwiseRollAndUprightNominalView)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  MarkerView view;
  GroundTruthFrame t = exact_ground_truth("f", artwork, course_camera(), camera_T_marker(view, course_camera().parameters));
  // Upright: red (p1) top-left, p2 to its right, p4 below it; 0.25 m at 0.5 m = 411.5 px.
  EXPECT_LT(t.geometry->points[0].x, t.geometry->points[1].x);
  EXPECT_LT(t.geometry->points[0].y, t.geometry->points[3].y);
  const double p1_to_p2_mm = artwork.reference_points[1].x - artwork.reference_points[0].x;  // 1 mm per artwork px
  EXPECT_NEAR(t.geometry->points[1].x - t.geometry->points[0].x, p1_to_p2_mm * 0.001 * 823 / 0.5, 1e-6);
  view.roll_deg = 90;  // clockwise in the image: p1 goes to the top-right
  t = exact_ground_truth("f", artwork, course_camera(), camera_T_marker(view, course_camera().parameters));
  EXPECT_GT(t.geometry->points[0].x, 512);
  EXPECT_LT(t.geometry->points[0].y, 384);
}

}  // namespace
}  // namespace vservo
