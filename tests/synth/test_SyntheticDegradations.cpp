// SPDX-License-Identifier: GPL-2.0-or-later
// The synthetic degradations do what they say and keep the geometry: a normalised, centred
// motion-blur kernel; gradient, gain, gamma and JPEG.

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <vservo/synth/SyntheticDegradations.h>

namespace vservo {
namespace {

TEST(SyntheticDegradations, MotionBlurKernelIsNormalisedAndCentred)
{
  for (const double length : {0.0, 1.0, 2.5, 7.0, 40.0})
    for (const double angle : {0.0, 0.3, CV_PI / 2, 2.0}) {
      const cv::Mat k = motion_blur_kernel(length, angle);
      EXPECT_NEAR(cv::sum(k)[0], 1.0, 1e-5);
      const cv::Moments m = cv::moments(k);
      const double c = (k.cols - 1) / 2.0;
      EXPECT_NEAR(m.m10 / m.m00, c, 1e-4) << "length " << length;
      EXPECT_NEAR(m.m01 / m.m00, c, 1e-4);
      // Its spread along the path is that of a uniform segment: length^2 / 12.
      const double along = (m.mu20 * std::cos(angle) * std::cos(angle) + 2 * m.mu11 * std::cos(angle) * std::sin(angle) +
                            m.mu02 * std::sin(angle) * std::sin(angle)) / m.m00;
      if (length >= 2.5) {
        EXPECT_NEAR(along, length * length / 12.0, 0.05 * length * length / 12.0 + 0.2);
      }
    }
}

TEST(SyntheticDegradations, GradientGainGammaAndJpegDoWhatTheySay)
{
  const cv::Mat grey(100, 200, CV_8UC3, cv::Scalar(100, 100, 100));
  SyntheticConditions c;
  c.gradient = 0.5;
  c.gradient_origin = {100, 50};
  c.gradient_half_length_px = 100;
  cv::Mat lit = grey.clone();
  apply_synthetic_conditions(lit, c, 0);
  EXPECT_EQ(lit.at<cv::Vec3b>(50, 100)[1], 100);  // unchanged at the origin
  EXPECT_NEAR(lit.at<cv::Vec3b>(50, 199)[1], 150, 1);   // 1 + 0.5 at +half length (99 px: 149.5)
  EXPECT_NEAR(lit.at<cv::Vec3b>(50, 0)[1], 50, 1);
  SyntheticConditions g;
  g.sensor.illumination_gain = 2.0;
  g.gamma = 2.0;
  cv::Mat dark = grey.clone();
  apply_synthetic_conditions(dark, g, 0);
  EXPECT_NEAR(dark.at<cv::Vec3b>(10, 10)[0], 255.0 * std::pow(200 / 255.0, 2.0), 1);
  SyntheticConditions j;
  j.jpeg_quality = 5;
  cv::Mat edge = grey.clone();
  cv::rectangle(edge, cv::Rect(50, 20, 60, 50), cv::Scalar(0, 0, 255), cv::FILLED);
  cv::Mat compressed = edge.clone();
  apply_synthetic_conditions(compressed, j, 0);
  EXPECT_GT(cv::norm(compressed, edge, cv::NORM_L1), 1000.0);  // JPEG at quality 5 is lossy
  SyntheticConditions none;
  cv::Mat same = edge.clone();
  apply_synthetic_conditions(same, none, 0);
  EXPECT_EQ(cv::norm(same, edge, cv::NORM_L1), 0.0);
  SyntheticConditions bad;
  bad.jpeg_quality = 101;
  EXPECT_THROW(apply_synthetic_conditions(same, bad, 0), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
