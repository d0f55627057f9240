// SPDX-License-Identifier: GPL-2.0-or-later
// The synthetic scene renders the marker where the ground truth says, and a frame with a point
// outside the image is invisible.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/camera/CameraModel.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

// Coverage-weighted centroid of one disc colour of the colour marker near `seed` (plate pure
// green, discs pure red/blue: an edge pixel's disc channel is the disc's coverage).
cv::Point2d disc_centroid(const cv::Mat &bgr, bool red, const cv::Point2d &seed, int radius)
{
  cv::Point2d sum(0, 0);
  double total = 0;
  for (int y = std::max(0, int(seed.y) - radius); y < std::min(bgr.rows, int(seed.y) + radius); ++y)
    for (int x = std::max(0, int(seed.x) - radius); x < std::min(bgr.cols, int(seed.x) + radius); ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      const int disc = red ? p[2] : p[0], other = red ? p[0] : p[2];
      if (other > 20 || std::abs(disc + p[1] - 255) > 20)
        continue;
      sum += (disc / 255.0) * cv::Point2d(x, y);
      total += disc / 255.0;
    }
  return total > 0 ? sum / total : cv::Point2d(-1e9, -1e9);
}

TEST(SyntheticScene, RenderedDiscsAreWhereTheGroundTruthSays)
{
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::color), draw_default_background());
  // Fronto-parallel views (any roll, position, distance): the projection is affine, so each
  // disc's area centroid is exactly its projected centre.
  for (const MarkerView &view : {MarkerView{{512, 384}, 0.5, 0, 0, 0}, MarkerView{{380, 470}, 0.7, 37, 0, 0},
                                 MarkerView{{650, 300}, 1.2, -110, 0, 0}}) {
    const SyntheticFrame frame = scene.render(view, {}, 0, "f.png");
    ASSERT_TRUE(frame.truth.visible);
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d truth = frame.truth.geometry->points[k];
      // A window 1.4 disc radii wide: the whole disc, nothing of its neighbours.
      const int window = static_cast<int>(1.4 * 0.035 * course_camera().parameters.get_px() / view.distance_m) + 3;
      const cv::Point2d rendered = disc_centroid(frame.image, k == 0, truth, window);
      EXPECT_LT(cv::norm(rendered - truth), 0.1) << "p" << k + 1 << " at distance " << view.distance_m;
    }
  }
}

TEST(SyntheticScene, PointOutsideTheImageMakesTheFrameInvisible)
{
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::texture), draw_default_background());
  MarkerView view;
  view.centre_px = {100, 384};  // the plate's left corners leave the image
  const GroundTruthFrame t = scene.ground_truth(view, "f");
  EXPECT_FALSE(t.visible);
  EXPECT_FALSE(t.trusted);
  EXPECT_TRUE(t.geometry);
  view.centre_px = {512, 384};
  EXPECT_TRUE(scene.ground_truth(view, "f").visible);
}

}  // namespace
}  // namespace vservo
