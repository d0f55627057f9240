// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz-style check of the markers' detectors: random hard views (any pose the hard sequences
// have, blur, motion blur, light gain and gradient, gamma, noise, an occluder in some views,
// the plate pushed onto the image border in others), rendered with their exact ground truth.
// Each frame is either reported found with every point within 2 px of the truth, or not
// found: never a wrong point. VSERVO_RANDOM_HARD_VIEWS sets the number of views per marker
// (default 12, so that the case stays within the suite's time; the run uses 1000).

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

int views_per_marker()
{
  const char *text = std::getenv("VSERVO_RANDOM_HARD_VIEWS");
  return text ? std::max(1, std::atoi(text)) : 12;
}

MarkerView random_view(cv::RNG &rng, const cv::Size &image)
{
  MarkerView v;
  v.distance_m = rng.uniform(0.4, 0.9);
  v.roll_deg = rng.uniform(-180.0, 180.0);
  v.tilt_x_deg = rng.uniform(-45.0, 45.0);
  v.tilt_y_deg = rng.uniform(-45.0, 45.0);
  v.centre_px = {rng.uniform(300.0, image.width - 300.0), rng.uniform(230.0, image.height - 230.0)};
  if (rng.uniform(0.0, 1.0) < 0.15)
    (rng.uniform(0, 2) ? v.centre_px.x : v.centre_px.y) = rng.uniform(0, 2) ? 0.0 : (rng.uniform(0, 2) ? image.width : image.height);
  return v;
}

SyntheticConditions random_conditions(cv::RNG &rng, const SyntheticScene &scene, const MarkerView &view)
{
  SyntheticConditions c;
  c.sensor.illumination_gain = rng.uniform(0.3, 1.8);
  c.sensor.blur_sigma_px = rng.uniform(0.0, 4.0);
  c.sensor.noise_sigma = rng.uniform(0.0, 8.0);
  c.gradient = rng.uniform(0.0, 0.8);
  c.gradient_angle_rad = rng.uniform(0.0, 2 * CV_PI);
  c.motion_blur_px = rng.uniform(0.0, 20.0);
  c.motion_blur_angle_rad = rng.uniform(0.0, CV_PI);
  c.gamma = rng.uniform(0.7, 1.4);
  if (rng.uniform(0.0, 1.0) < 0.3) {
    // A rectangle over up to a quarter of the plate, anywhere on it.
    const cv::Matx33d H = scene.ground_truth(view, "f.png").geometry->artwork_to_image;
    const double w = scene.artwork().image.getWidth(), h = scene.artwork().image.getHeight();
    const double side = rng.uniform(0.15, 0.5), x = rng.uniform(0.0, 1.0 - side), y = rng.uniform(0.0, 1.0 - side);
    Occluder o;
    for (const cv::Point2d &a : {cv::Point2d(x, y), cv::Point2d(x + side, y), cv::Point2d(x + side, y + side),
                                 cv::Point2d(x, y + side)}) {
      const cv::Vec3d q = H * cv::Vec3d(a.x * w, a.y * h, 1.0);
      o.polygon.emplace_back(q[0] / q[2], q[1] / q[2]);
    }
    o.bgr = cv::Scalar(rng.uniform(40, 200), rng.uniform(40, 200), rng.uniform(40, 200));
    c.occluders.push_back(o);
  }
  return c;
}

class RandomHardViews : public ::testing::TestWithParam<std::string> {};

TEST_P(RandomHardViews, EveryReportedPointIsWithin2PxOfTheTruth)
{
  const MarkerKind kind = parse_marker_kind(GetParam());
  SyntheticScene scene(course_camera(), make_marker_artwork(kind), draw_cluttered_background(11));
  const std::unique_ptr<MarkerDetector> detector = make_detector(GetParam());
  cv::RNG rng(2500 + static_cast<int>(kind));
  int found = 0;
  const int views = views_per_marker();
  for (int k = 0; k < views; ++k) {
    const MarkerView view = random_view(rng, scene.camera().image_size);
    const SyntheticConditions conditions = random_conditions(rng, scene, view);
    const SyntheticFrame frame = scene.render(view, conditions, static_cast<std::uint64_t>(k), "f.png");
    const MarkerDetection d = detector->detect(frame.image);
    if (!d.found) {
      EXPECT_FALSE(d.reason.empty()) << "view " << k;
      continue;
    }
    ++found;
    ASSERT_EQ(d.points.size(), 4u);
    for (int p = 0; p < 4; ++p)
      EXPECT_LE(std::hypot(d.points[p].get_u() - frame.truth.geometry->points[p].x,
                           d.points[p].get_v() - frame.truth.geometry->points[p].y),
                2.0)
          << "view " << k << ", point " << p + 1 << " (distance " << view.distance_m << " m, motion blur "
          << conditions.motion_blur_px << " px, blur " << conditions.sensor.blur_sigma_px << " px, occluded "
          << !conditions.occluders.empty() << ")";
  }
  RecordProperty("found", found);
  RecordProperty("views", views);
}

// The texture detector (3 px under 10 px of motion blur with sigma 3) and the AprilTag library
// (5 px under 20 px of motion blur) still report points off on such views: not yet here.
INSTANTIATE_TEST_SUITE_P(Markers, RandomHardViews, ::testing::Values("color", "thinline", "thickline"));

}  // namespace
}  // namespace vservo
