// SPDX-License-Identifier: GPL-2.0-or-later
// The colour and texture detectors on rendered views under one hard condition each (an
// occluder, blur, the plate partly out of view), checked against the scene's exact ground
// truth: found with every point near the truth where the detector is meant to cope, and never
// a point off (a detection is right or "not found").

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/camera/CameraModel.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerKind.h>
#include <vservo/sim/ClutterBackground.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

struct Scored {
  MarkerDetection detection;
  GroundTruthFrame truth;
  double max_error = INFINITY;
};

class HardView : public ::testing::TestWithParam<std::string> {
protected:
  HardView()
      : kind_(parse_marker_kind(GetParam())),
        scene_(course_camera(), make_marker_artwork(kind_), draw_cluttered_background(7)),
        detector_(make_detector(GetParam()))
  {
  }

  Scored detect(const MarkerView &view, const SyntheticConditions &conditions)
  {
    const SyntheticFrame frame = scene_.render(view, conditions, 3, "f.png");
    Scored s{detector_->detect(frame.image), frame.truth, INFINITY};
    if (s.detection.found) {
      s.max_error = 0.0;
      for (int k = 0; k < 4; ++k)
        s.max_error = std::max(s.max_error, std::hypot(s.detection.points[k].get_u() - s.truth.geometry->points[k].x,
                                                       s.detection.points[k].get_v() - s.truth.geometry->points[k].y));
    }
    return s;
  }

  /// An occluder over the artwork rectangle [x0, x1] x [y0, y1] of the plate seen in `view`.
  SyntheticConditions occluded(const MarkerView &view, double x0, double y0, double x1, double y1) const
  {
    const cv::Matx33d H = scene_.ground_truth(view, "f.png").geometry->artwork_to_image;
    const double w = scene_.artwork().image.getWidth(), h = scene_.artwork().image.getHeight();
    SyntheticConditions c;
    Occluder o;
    for (const cv::Point2d &a : {cv::Point2d(x0, y0), cv::Point2d(x1, y0), cv::Point2d(x1, y1), cv::Point2d(x0, y1)}) {
      const cv::Vec3d q = H * cv::Vec3d(a.x * w, a.y * h, 1.0);
      o.polygon.emplace_back(q[0] / q[2], q[1] / q[2]);
    }
    o.bgr = cv::Scalar(120, 110, 100);
    c.occluders.push_back(o);
    return c;
  }

  MarkerKind kind_;
  SyntheticScene scene_;
  std::unique_ptr<MarkerDetector> detector_;
};

/// A tilted view the project's hard sequences have: 0.6 m, turned and tilted about both axes.
MarkerView tilted_view()
{
  MarkerView v;
  v.centre_px = {500, 400};
  v.distance_m = 0.6;
  v.roll_deg = 20;
  v.tilt_x_deg = 25;
  v.tilt_y_deg = -20;
  return v;
}

TEST_P(HardView, AnOccluderOverAFifthOfThePlateLeavesEveryPointRight)
{
  // Over the second reference point's disc (colour) or the picture's upper right part: 18 %
  // of the plate.
  const Scored s = detect(tilted_view(), occluded(tilted_view(), 0.5, 0.12, 0.9, 0.57));
  ASSERT_TRUE(s.detection.found) << s.detection.reason;
  EXPECT_LT(s.max_error, 1.0);
}

TEST_P(HardView, AnOccluderCuttingIntoAFeatureGivesNoPointOff)
{
  // Across the edge of the colour marker's second disc: the cut disc's centroid moves, the
  // points must not.
  for (const double edge : {0.62, 0.66, 0.7, 0.74}) {
    const Scored s = detect(tilted_view(), occluded(tilted_view(), edge, 0.1, 0.95, 0.5));
    if (s.detection.found)
      EXPECT_LT(s.max_error, 1.0) << "occluder from " << edge;
    else
      EXPECT_FALSE(s.detection.reason.empty());
  }
}

TEST_P(HardView, MotionBlurAndGaussianBlurOf4PxLeaveEveryPointRight)
{
  // 20 px of motion blur for the colour marker; the texture detector's keypoints are lost
  // beyond about 8 px on this tilted view, and its alignment of a sharp reference to a frame
  // blurred by sigma 4 is within the 2 px of a right point, not the 1 px of the colour discs.
  SyntheticConditions motion;
  motion.motion_blur_px = GetParam() == "color" ? 20 : 8;
  motion.motion_blur_angle_rad = 0.7;
  SyntheticConditions gaussian;
  gaussian.sensor.blur_sigma_px = 4;
  for (const SyntheticConditions &c : {motion, gaussian}) {
    const Scored s = detect(tilted_view(), c);
    const char *which = c.motion_blur_px > 0 ? "motion blur" : "Gaussian blur";
    ASSERT_TRUE(s.detection.found) << which << ": " << s.detection.reason;
    EXPECT_LT(s.max_error, GetParam() == "color" ? 1.0 : 2.0) << which;
  }
}

TEST_P(HardView, APlatePartlyOutOfViewGivesAllFourPointsAndWhichAreInside)
{
  // Turned by 45 degrees and moved right until the rightmost reference point leaves the image:
  // most of the plate stays in view.
  MarkerView view;
  view.roll_deg = 45;
  view.distance_m = 0.55;
  const cv::Size image = scene_.camera().image_size;
  for (view.centre_px.x = 512; view.centre_px.x < 1400; view.centre_px.x += 2) {
    const GroundTruthFrame t = scene_.ground_truth(view, "f.png");
    if (std::any_of(t.geometry->points.begin(), t.geometry->points.end(),
                    [&](const cv::Point2d &p) { return p.x > image.width + 8; }))
      break;
  }
  const Scored s = detect(view, {});
  ASSERT_TRUE(s.detection.found) << s.detection.reason;
  EXPECT_LT(s.max_error, 1.5);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(s.detection.inside[k], s.truth.geometry->points[k].x <= image.width - 1) << "point " << k + 1;
  EXPECT_EQ(std::count(s.detection.inside.begin(), s.detection.inside.end(), false), 1);
}

TEST_P(HardView, APlateMostlyOutOfViewIsNotFound)
{
  MarkerView view;
  view.centre_px = {1024 + 60, 384};  // less than half of the plate in view
  const Scored s = detect(view, {});
  EXPECT_FALSE(s.detection.found);
  EXPECT_FALSE(s.detection.reason.empty());
}

INSTANTIATE_TEST_SUITE_P(ColorAndTexture, HardView, ::testing::Values("color", "texture"));

}  // namespace
}  // namespace vservo
