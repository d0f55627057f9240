// SPDX-License-Identifier: GPL-2.0-or-later
// Colour classes of measured pixels, and the discs they make on the colour marker's plate.

#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "support/ColorMarkerColours.h"
#include <vservo/features/color/ColorSegmentation.h>

namespace vservo {
namespace {

using test::kBlue;
using test::kFoam;
using test::kPlate;
using test::kRed;

cv::Vec3b scaled(const cv::Vec3b &bgr, double factor)
{
  return cv::Vec3b(cv::saturate_cast<uchar>(bgr[0] * factor), cv::saturate_cast<uchar>(bgr[1] * factor),
                   cv::saturate_cast<uchar>(bgr[2] * factor));
}

TEST(ColorSegmentation, ClassesAreRatiosSoBrightnessDoesNotChangeThem)
{
  const ColorClassifier classify{ColorMarkerParams{}};
  for (const double factor : {0.6, 1.0, 1.6}) {
    EXPECT_EQ(classify(scaled(kPlate, factor)), ColorClass::plate) << factor;
    EXPECT_EQ(classify(scaled(kRed, factor)), ColorClass::red) << factor;
    EXPECT_EQ(classify(scaled(kBlue, factor)), ColorClass::blue) << factor;
    EXPECT_EQ(classify(scaled(kFoam, factor)), ColorClass::other) << factor;
  }
  // The brightest plate of the hard sequence is nearly cyan (G/B = 1.07), still plate.
  EXPECT_EQ(classify(cv::Vec3b(161, 173, 113)), ColorClass::plate);
  EXPECT_EQ(classify(cv::Vec3b(8, 6, 14)), ColorClass::other) << "too dark to have a colour";
  EXPECT_EQ(classify(cv::Vec3b(128, 128, 128)), ColorClass::other) << "grey";
}

TEST(ColorSegmentation, KeepsOnlyDiscsSurroundedByThePlate)
{
  cv::Mat frame(400, 600, CV_8UC3, kFoam);
  cv::rectangle(frame, cv::Rect(50, 50, 250, 250), kPlate, cv::FILLED);
  cv::circle(frame, {120, 120}, 35, kRed, cv::FILLED);
  cv::circle(frame, {230, 120}, 35, kBlue, cv::FILLED);
  cv::circle(frame, {450, 200}, 35, kRed, cv::FILLED);          // a red thing off the plate
  cv::rectangle(frame, cv::Rect(80, 220, 150, 8), kBlue, cv::FILLED);  // a blue line on it: far too thin
  const std::vector<DiscBlob> blobs = find_disc_blobs(frame, ColorMarkerParams{});
  ASSERT_EQ(blobs.size(), 2u);
  for (const DiscBlob &b : blobs) {
    const cv::Point2d expected = b.color == DiscColor::red ? cv::Point2d(120, 120) : cv::Point2d(230, 120);
    EXPECT_LT(cv::norm(b.centre - expected), 2.0);
    EXPECT_NEAR(b.area, CV_PI * 35 * 35, 0.1 * CV_PI * 35 * 35);
  }
}

}  // namespace
}  // namespace vservo
