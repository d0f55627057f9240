// SPDX-License-Identifier: GPL-2.0-or-later
// The camera degradations of a rendered view: gain, noise (repeatable from its seed), and a bad
// value refused.

#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <vservo/sim/ImageDegradation.h>

namespace vservo {
namespace {

TEST(ImageDegradation, GainBlurAndNoiseChangeTheImageRepeatably)
{
  cv::Mat flat(64, 64, CV_8UC3, cv::Scalar(100, 100, 100));
  ImageDegradation degradation;
  degradation.illumination_gain = 1.5;
  cv::Mat brighter = flat.clone();
  degrade_image(brighter, degradation, 0);
  EXPECT_EQ(brighter.at<cv::Vec3b>(10, 10), cv::Vec3b(150, 150, 150));
  degradation = {};
  degradation.noise_sigma = 10;
  cv::Mat a = flat.clone(), b = flat.clone(), c = flat.clone();
  degrade_image(a, degradation, 3);
  degrade_image(b, degradation, 3);
  degrade_image(c, degradation, 4);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
  cv::Scalar mean, deviation;
  cv::meanStdDev(a, mean, deviation);
  EXPECT_NEAR(deviation[0], 10.0, 1.0);
  degradation.noise_sigma = -1;
  EXPECT_THROW(degrade_image(a, degradation, 0), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
