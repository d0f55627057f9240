// The line-grid detectors on hard rendered views (motion blur, defocus) against the exact
// truth of the renderer: every point a detector reports lies within 2 px of the exact
// projection, and nearly every view is found.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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
/// were found.
int found_within_2px(MarkerKind marker, const std::vector<HardView> &views)
{
  const std::string name = marker_kind_name(marker);
  SyntheticScene scene(course_camera(), make_marker_artwork(marker), draw_default_background());
  const std::unique_ptr<MarkerDetector> detector = make_detector(name);
  int found = 0;
  for (std::size_t k = 0; k < views.size(); ++k) {
    const SyntheticFrame frame = scene.render(views[k].view, views[k].conditions, k + 1, name);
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
  EXPECT_GE(found_within_2px(GetParam(), views), 11);
}

TEST_P(HardLineGridViews, DefocusUpToSigma4PxIsFoundWithin2Px)
{
  const std::vector<HardView> views = varied_views(12, [](int k, SyntheticConditions &c) {
    c.sensor.blur_sigma_px = 2.5 + 1.5 * (k % 4) / 3.0;  // 2.5 .. 4
  });
  EXPECT_GE(found_within_2px(GetParam(), views), 11);
}

INSTANTIATE_TEST_SUITE_P(LineGrid, HardLineGridViews, ::testing::Values(MarkerKind::thinline, MarkerKind::thickline),
                         [](const auto &info) { return marker_kind_name(info.param); });

}  // namespace
}  // namespace vservo
