// SPDX-License-Identifier: GPL-2.0-or-later
// The colour marker's reference order from the disc centres' geometry: clockwise from red, never mirrored.

#include <array>

#include <gtest/gtest.h>

#include <vservo/features/color/ColorMarkerLayout.h>

namespace vservo {
namespace {

namespace cm = color_marker;

TEST(ColorMarkerOrder, AllFourRotationsStartAtRedAndTurnClockwise)
{
  // A square in image coordinates listed clockwise on screen: TL, TR, BR, BL.
  const std::array<cv::Point2d, 4> square{cv::Point2d(100, 100), cv::Point2d(200, 100), cv::Point2d(200, 200),
                                          cv::Point2d(100, 200)};
  for (int red = 0; red < 4; ++red) {
    // Shuffle the input so the order comes from geometry, not from the listing.
    const std::array<int, 4> listing{(red + 2) % 4, red, (red + 3) % 4, (red + 1) % 4};
    std::array<cv::Point2d, 4> shuffled;
    for (int k = 0; k < 4; ++k)
      shuffled[k] = square[listing[k]];
    const auto order = cm::clockwise_order(shuffled, 1);  // listing[1] is the red corner
    ASSERT_TRUE(order) << red;
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(shuffled[(*order)[k]], square[(red + k) % 4]) << "rotation " << red << " point p" << k + 1;
  }
}

TEST(ColorMarkerOrder, AMirroredListingIsNeverReturnedAndNonConvexLayoutsAreRejected)
{
  // Listed counter-clockwise (the mirror image's order): the result is still clockwise, so
  // p2 is the corner that follows red clockwise, never the mirrored one.
  const std::array<cv::Point2d, 4> counter_clockwise{cv::Point2d(100, 100), cv::Point2d(100, 200),
                                                     cv::Point2d(200, 200), cv::Point2d(200, 100)};
  const auto order = cm::clockwise_order(counter_clockwise, 0);
  ASSERT_TRUE(order);
  EXPECT_EQ((*order), (std::array<int, 4>{0, 3, 2, 1}));
  // A bow-tie cannot be ordered into a mirrored quadrilateral either: the angular order untangles it.
  // Layouts no plate seen from the front produces: one disc inside the others' triangle, collinear discs.
  EXPECT_FALSE(cm::clockwise_order({cv::Point2d(100, 100), cv::Point2d(300, 100), cv::Point2d(200, 300),
                                    cv::Point2d(200, 160)},
                                   0));
  EXPECT_FALSE(cm::clockwise_order({cv::Point2d(0, 0), cv::Point2d(100, 0), cv::Point2d(200, 0), cv::Point2d(100, 1)},
                                   0));
}

}  // namespace
}  // namespace vservo
