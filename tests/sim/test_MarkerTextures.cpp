// SPDX-License-Identifier: GPL-2.0-or-later
// The markers' artwork: the colour discs' area and centre, and the line markers' lines where
// the ground truth puts them.

#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/features/color/ColorMarkerLayout.h>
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
  const double r = color_marker::kDiscRadius;
  EXPECT_NEAR(area, CV_PI * r * r, 0.002 * CV_PI * r * r);
  EXPECT_NEAR(sum.x / area, color_marker::kArtworkPoints[0].x, 0.01);
  EXPECT_NEAR(sum.y / area, color_marker::kArtworkPoints[0].y, 0.01);
  EXPECT_EQ(art[177][175].B, 255);
  EXPECT_EQ(art[5][5].G, 255);
}

// Where row `row` of the artwork, interpolated linearly between pixels as the renderer's
// bilinear lookup does, crosses half-way between white and black, in columns from..to: where
// the line detectors put the edges.
std::vector<double> half_level_crossings(const vpImage<vpRGBa> &art, unsigned row, int from, int to)
{
  std::vector<double> crossings;
  for (int j = from; j < to; ++j) {
    const double a = art[row][j].G - 127.5, b = art[row][j + 1].G - 127.5;
    if (a * b < 0)
      crossings.push_back(j + a / (a - b));
  }
  return crossings;
}

TEST(MarkerTextures, LineMarkersHaveTheirLinesWhereTheGroundTruthSays)
{
  const vpImage<vpRGBa> thin = draw_thinline_marker();
  // Row 124 crosses the three vertical lines, 2 px wide.
  for (const double x : {36.503, 71.72, 212.497}) {
    const std::vector<double> edges = half_level_crossings(thin, 124, int(x) - 4, int(x) + 4);
    ASSERT_EQ(edges.size(), 2u) << "line x = " << x;
    EXPECT_NEAR((edges[0] + edges[1]) / 2, x, 0.01) << "line x = " << x;
    EXPECT_NEAR(edges[1] - edges[0], 2.0, 0.01) << "line x = " << x;
  }
  const std::vector<double> bar = half_level_crossings(draw_thickline_marker(), 124, 25, 80);
  ASSERT_EQ(bar.size(), 2u);
  EXPECT_NEAR(bar[0], 34.26, 0.01);
  EXPECT_NEAR(bar[1], 69.72, 0.01);
}

}  // namespace
}  // namespace vservo
