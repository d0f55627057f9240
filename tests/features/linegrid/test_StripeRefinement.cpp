// SPDX-License-Identifier: GPL-2.0-or-later
// A stripe's centreline refined from the image against the homography it was rendered through:
// thin lines and the bar, long views, a cable across a stripe; and two lines' intersection.

#include <algorithm>
#include <cmath>
#include <optional>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "support/LineGridViews.h"
#include <vservo/core/Homography.h>
#include <vservo/features/linegrid/GreySampler.h>
#include <vservo/features/linegrid/LineGridGeometry.h>
#include <vservo/features/linegrid/LineGridParams.h>
#include <vservo/features/linegrid/StripeRefinement.h>

namespace vservo {
namespace {

using test::plate_homography;
using test::render;

TEST(StripeRefinement, CentrelineMatchesTheHomographyForThinLinesAndTheBar)
{
  const LineGridMarker m = thick_line_marker();
  const LineGridParams params = default_line_grid_params("thickline");
  for (const double tilt : {0.0, 50.0}) {
    const cv::Matx33d H = plate_homography(21.0, tilt);
    cv::Mat grey;
    cv::cvtColor(render(m.stripes, H), grey, cv::COLOR_BGR2GRAY);
    const GreySampler sampler(grey);
    for (int index = 0; index < static_cast<int>(m.stripes.size()); ++index) {
      // Started from a homography 2 px off, as the coarse search leaves it.
      const cv::Matx33d off = cv::Matx33d(1, 0, 1.5, 0, 1, -1.3, 0, 0, 1) * H;
      const std::optional<ImageLine> line = refine_stripe(sampler, m, index, off, params.edge_search, params.profile_spacing, params);
      ASSERT_TRUE(line.has_value()) << index;
      for (const double along : {40.0, 210.0}) {
        const cv::Point2d p = apply_homography(H, stripe_point(m.stripes[index], 0.0, along));
        EXPECT_LT(std::abs((*line)[0] * p.x + (*line)[1] * p.y + (*line)[2]), 0.06)
            << "stripe " << index << " tilt " << tilt << " at " << along;
      }
    }
  }
}

/// The largest distance of H's image of the stripe's centreline (sampled along the plate) from `line`.
double centreline_distance(const ImageLine &line, const cv::Matx33d &H, const Stripe &stripe)
{
  double worst = 0.0;
  for (double along = 40.0; along <= 210.0; along += 10.0) {
    const cv::Point2d p = apply_homography(H, stripe_point(stripe, 0.0, along));
    worst = std::max(worst, std::abs(line[0] * p.x + line[1] * p.y + line[2]));
  }
  return worst;
}

TEST(StripeRefinement, ALargeViewIsFitFromAtMostMaxProfilesAsPrecisely)
{
  // At 0.4 m the lines are about 500 px long: 250 profiles at the 2 px spacing, capped to 64.
  const LineGridMarker m = thick_line_marker();
  const LineGridParams params = default_line_grid_params("thickline");
  ASSERT_EQ(params.max_profiles, 64);
  const cv::Matx33d H = plate_homography(8.0, 20.0, 0.4);
  cv::Mat grey;
  cv::cvtColor(render(m.stripes, H), grey, cv::COLOR_BGR2GRAY);
  const GreySampler sampler(grey);
  for (int index = 0; index < static_cast<int>(m.stripes.size()); ++index) {
    const std::optional<ImageLine> line =
        refine_stripe(sampler, m, index, H, params.edge_search, params.profile_spacing, params);
    ASSERT_TRUE(line.has_value()) << index;
    EXPECT_LT(centreline_distance(*line, H, m.stripes[index]), 0.06) << "stripe " << index;
  }
}

TEST(StripeRefinement, ADarkCableAcrossAStripeDoesNotPullItsLine)
{
  // A 5 px dark cable crossing each thin stripe at a shallow angle spoils a run of its
  // profiles; the robust fit leaves them out.
  const LineGridMarker m = thick_line_marker();
  const LineGridParams params = default_line_grid_params("thickline");
  const cv::Matx33d H = plate_homography(0.0, 0.0);
  cv::Mat grey;
  cv::cvtColor(render(m.stripes, H), grey, cv::COLOR_BGR2GRAY);
  for (int index = 1; index < static_cast<int>(m.stripes.size()); ++index) {
    const Stripe &stripe = m.stripes[index];
    cv::Mat spoilt = grey.clone();
    const cv::Point2d from = apply_homography(H, stripe_point(stripe, -12.0, 90.0));
    const cv::Point2d to = apply_homography(H, stripe_point(stripe, 12.0, 150.0));
    cv::line(spoilt, from, to, cv::Scalar(40), 5, cv::LINE_AA);
    const GreySampler sampler(spoilt);
    const std::optional<ImageLine> line =
        refine_stripe(sampler, m, index, H, params.edge_search, params.profile_spacing, params);
    ASSERT_TRUE(line.has_value()) << index;
    EXPECT_LT(centreline_distance(*line, H, stripe), 0.1) << "stripe " << index;
  }
}

TEST(StripeRefinement, IntersectionOfTwoLines)
{
  // x = 3 and y = -2, and two diagonals through (1, 1).
  EXPECT_NEAR(intersect({1, 0, -3}, {0, 1, 2})->x, 3.0, 1e-12);
  EXPECT_NEAR(intersect({1, 0, -3}, {0, 1, 2})->y, -2.0, 1e-12);
  const double r = std::sqrt(0.5);
  const std::optional<cv::Point2d> p = intersect({r, r, -2 * r}, {r, -r, 0});
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 1.0, 1e-12);
  EXPECT_NEAR(p->y, 1.0, 1e-12);
  EXPECT_FALSE(intersect({1, 0, -3}, {1, 0, 4}).has_value());
}

}  // namespace
}  // namespace vservo
