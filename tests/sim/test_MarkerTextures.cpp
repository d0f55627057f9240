// The markers' artwork: the colour discs' area and centre, and the line markers' lines where
// the ground truth puts them.

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/sim/MarkerTextures.h>

namespace vservo {
namespace {

TEST(MarkerTextures, ColorDiscsHaveTheirAreaAndCentre)
{
  const vpImage<vpRGBa> art = draw_color_marker();
  ASSERT_EQ(art.getWidth(), 250u);
  ASSERT_EQ(art.getHeight(), 250u);
  cv::Point2d sum(0, 0);
  double area = 0;
  for (unsigned i = 0; i < 125; ++i)
    for (unsigned j = 0; j < 125; ++j) {
      const double coverage = art[i][j].R / 255.0;  // only the red disc is in this quadrant
      sum += coverage * cv::Point2d(j, i);
      area += coverage;
    }
  EXPECT_NEAR(area, CV_PI * 35 * 35, 0.002 * CV_PI * 35 * 35);
  EXPECT_NEAR(sum.x / area, 70.0, 0.01);
  EXPECT_NEAR(sum.y / area, 71.5, 0.01);
  EXPECT_EQ(art[177][175].B, 255);
  EXPECT_EQ(art[5][5].G, 255);
}

TEST(MarkerTextures, LineMarkersHaveTheirLinesWhereTheGroundTruthSays)
{
  const vpImage<vpRGBa> thin = draw_thinline_marker();
  // Row 124 crosses the three vertical lines: darkness-weighted centres of each.
  for (const double x : {36.503, 71.72, 212.497}) {
    double sum = 0, weight = 0;
    for (int j = int(x) - 4; j <= int(x) + 4; ++j) {
      const double dark = 1.0 - thin[124][j].G / 255.0;
      sum += dark * j;
      weight += dark;
    }
    EXPECT_NEAR(sum / weight, x, 0.03) << "line x = " << x;
    EXPECT_NEAR(weight, 2.0, 0.05);
  }
  const vpImage<vpRGBa> thick = draw_thickline_marker();
  double sum = 0, weight = 0;
  for (int j = 25; j < 80; ++j) {
    const double dark = 1.0 - thick[124][j].G / 255.0;
    sum += dark * j;
    weight += dark;
  }
  EXPECT_NEAR(sum / weight, (34.26 + 69.72) / 2, 0.02);
  EXPECT_NEAR(weight, 69.72 - 34.26, 0.05);
}

}  // namespace
}  // namespace vservo
