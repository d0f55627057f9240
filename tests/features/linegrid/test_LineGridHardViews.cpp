// SPDX-License-Identifier: GPL-2.0-or-later
// The line-grid detectors on hard rendered views (motion blur, defocus, occluders, a plate half
// out of view) against the exact truth of the renderer: every point a detector reports lies
// within 2 px of the exact projection, and (blur, occluders on 2a) enough views are found.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/core/Homography.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

struct HardView {
  MarkerView view;
  SyntheticConditions conditions;
};

/// The largest distance of a detection's points from the frame's exact reference points;
/// infinity when not found.
double worst_point_error(const MarkerDetection &d, const SyntheticFrame &frame)
{
  if (!d.found || d.points.size() != 4)
    return INFINITY;
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d truth = frame.truth.geometry->points[k];
    worst = std::max(worst, std::hypot(d.points[k].get_u() - truth.x, d.points[k].get_v() - truth.y));
  }
  return worst;
}

/// Renders each view of `marker`, checks every reported point within 2 px and returns how many
/// were found. `occluder_share` > 0: each view gets an opaque grey rectangle of that share of
/// the plate's area, centred on a different artwork point of the plate's inner part.
int found_within_2px(MarkerKind marker, const std::vector<HardView> &views, double occluder_share = 0.0)
{
  const std::string name = marker_kind_name(marker);
  SyntheticScene scene(course_camera(), make_marker_artwork(marker), draw_default_background());
  const std::unique_ptr<MarkerDetector> detector = make_detector(name);
  int found = 0;
  for (std::size_t k = 0; k < views.size(); ++k) {
    SyntheticConditions conditions = views[k].conditions;
    if (occluder_share > 0.0) {
      const cv::Matx33d H = scene.ground_truth(views[k].view, name).geometry->artwork_to_image;
      const double half = 0.5 * std::sqrt(occluder_share) * 250.0;  // artwork px
      const cv::Point2d centre(60.0 + 130.0 * ((k * 7) % 12) / 11.0, 60.0 + 130.0 * ((k * 5) % 12) / 11.0);
      Occluder o;
      for (const cv::Point2d &corner : {cv::Point2d(-half, -half), cv::Point2d(half, -half), cv::Point2d(half, half),
                                        cv::Point2d(-half, half)})
        o.polygon.push_back(apply_homography(H, centre + corner));
      o.bgr = cv::Scalar::all(40.0 + 15.0 * k);
      conditions.occluders.push_back(o);
    }
    const SyntheticFrame frame = scene.render(views[k].view, conditions, k + 1, name);
    const MarkerDetection d = detector->detect(frame.image);
    if (!d.found)
      continue;
    ++found;
    EXPECT_LT(worst_point_error(d, frame), 2.0) << name << " view " << k;
  }
  return found;
}

/// Views varied in pose (distance, roll, both tilts) with mild noise; `blur` sets each one's
/// blur from its index.
template <class Blur>
std::vector<HardView> varied_views(int count, Blur &&blur)
{
  std::vector<HardView> views;
  for (int k = 0; k < count; ++k) {
    HardView v;
    v.view.distance_m = 0.45 + 0.05 * (k % 5);
    v.view.roll_deg = 37.0 * k;
    v.view.tilt_x_deg = ((k % 3) - 1) * 25.0;
    v.view.tilt_y_deg = ((k % 4) - 1.5) * 14.0;
    v.view.centre_px = {512.0 + 40.0 * ((k % 3) - 1), 384.0 + 30.0 * ((k % 2) - 0.5)};
    v.conditions.sensor.noise_sigma = 3.0;
    blur(k, v.conditions);
    views.push_back(v);
  }
  return views;
}

class HardLineGridViews : public ::testing::TestWithParam<MarkerKind> {};

TEST_P(HardLineGridViews, MotionBlurUpTo20PxIsFoundWithin2Px)
{
  const std::vector<HardView> views = varied_views(12, [](int k, SyntheticConditions &c) {
    c.motion_blur_px = 10.0 + 10.0 * (k % 3) / 2.0;  // 10, 15, 20
    c.motion_blur_angle_rad = 0.45 * k;
    c.sensor.blur_sigma_px = 0.5;
  });
  EXPECT_GE(found_within_2px(GetParam(), views), 10);
}

TEST_P(HardLineGridViews, DefocusUpToSigma4PxIsFoundWithin2Px)
{
  const std::vector<HardView> views = varied_views(12, [](int k, SyntheticConditions &c) {
    c.sensor.blur_sigma_px = 2.5 + 1.5 * (k % 4) / 3.0;  // 2.5 .. 4
  });
  EXPECT_GE(found_within_2px(GetParam(), views), 11);
}

TEST_P(HardLineGridViews, OccludersOver8To25PercentOfThePlateGiveNoWrongPoint)
{
  // 2a's robust pass uses the remaining lines (its orientation line checks the model); 2b has no
  // stripe beyond its reference four and does not tolerate occluders, so it finds few of these.
  int found = 0;
  for (const double share : {0.08, 0.16, 0.25})
    found += found_within_2px(GetParam(), varied_views(12, [](int, SyntheticConditions &) {}), share);
  // What the 2a marker reaches today (the sharp pass alone: 4 of 36): far from every frame.
  if (GetParam() == MarkerKind::thinline) {
    EXPECT_GE(found, 8);
  }
}

TEST_P(HardLineGridViews, APlateHalfOutOfViewGivesNoWrongPoint)
{
  // Its centre on one of the four image borders: the reference points that remain in the image
  // must not be reported wrong (reporting them all from the model is not done yet).
  const std::vector<HardView> views = varied_views(8, [](int, SyntheticConditions &) {});
  std::vector<HardView> pushed = views;
  for (std::size_t k = 0; k < pushed.size(); ++k) {
    cv::Point2d &c = pushed[k].view.centre_px;
    const int border = static_cast<int>(k % 4);
    c = border == 0 ? cv::Point2d(0.0, c.y) : border == 1 ? cv::Point2d(1023.0, c.y)
        : border == 2 ? cv::Point2d(c.x, 0.0) : cv::Point2d(c.x, 767.0);
  }
  // The views are what the test means: some reference point outside the image.
  SyntheticScene scene(course_camera(), make_marker_artwork(GetParam()), draw_default_background());
  for (const HardView &v : pushed)
    ASSERT_FALSE(scene.ground_truth(v.view, "pushed").visible);
  found_within_2px(GetParam(), pushed);
}

INSTANTIATE_TEST_SUITE_P(LineGrid, HardLineGridViews, ::testing::Values(MarkerKind::thinline, MarkerKind::thickline),
                         [](const auto &info) { return marker_kind_name(info.param); });

}  // namespace
}  // namespace vservo
