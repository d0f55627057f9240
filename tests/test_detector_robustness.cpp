// Property tests: every registered detector, on random and adversarial images, never
// crashes and never reports a point that is non-finite or outside the image.

#include <cmath>
#include <iostream>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "features/DetectorFactory.h"

namespace vservo {
namespace {

// Runs the call and names the detector and case when it throws: a detector must answer
// "not found", never throw, on any image.
template <typename Call>
MarkerDetection answer_of(Call call, const std::string &what)
{
  try {
    return call();
  } catch (const std::exception &e) {
    ADD_FAILURE() << what << ": threw " << e.what();
  }
  return MarkerDetection::not_found();
}

void expect_sane(const MarkerDetection &result, const cv::Mat &image, const std::string &what)
{
  if (!result.found) {
    EXPECT_TRUE(result.points.empty()) << what << ": not found but points reported";
    return;
  }
  ASSERT_FALSE(result.points.empty()) << what;
  const auto inside = [&](const vpImagePoint &p) {
    return std::isfinite(p.get_u()) && std::isfinite(p.get_v()) && p.get_u() >= -0.5 && p.get_v() >= -0.5 &&
           p.get_u() <= image.cols - 0.5 && p.get_v() <= image.rows - 0.5;
  };
  for (const vpImagePoint &p : result.points)
    EXPECT_TRUE(inside(p)) << what << ": point (" << p.get_u() << ", " << p.get_v() << ") in a " << image.cols
                           << "x" << image.rows << " image";
  EXPECT_TRUE(inside(result.center)) << what;
}

std::vector<std::unique_ptr<MarkerDetector>> all_detectors()
{
  std::vector<std::unique_ptr<MarkerDetector>> detectors;
  for (const std::string &name : detector_names())
    detectors.push_back(make_detector(name));
  return detectors;
}

cv::Mat random_image(std::mt19937 &rng, int width, int height, int kind)
{
  cv::Mat image(height, width, CV_8UC3);
  switch (kind % 6) {
  case 0:  // uniform noise
    cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
    break;
  case 1:  // one constant colour
    image.setTo(cv::Scalar(rng() % 256, rng() % 256, rng() % 256));
    break;
  case 2: {  // stripes of random width and angle
    image.setTo(cv::Scalar::all(255));
    const double angle = (rng() % 180) * CV_PI / 180;
    const int period = 2 + static_cast<int>(rng() % 40);
    for (int k = -width - height; k < width + height; k += period) {
      const cv::Point2d c(width / 2.0 + k * std::cos(angle), height / 2.0 + k * std::sin(angle));
      const cv::Point2d d(-std::sin(angle) * (width + height), std::cos(angle) * (width + height));
      cv::line(image, c - d, c + d, cv::Scalar::all(0), 1 + static_cast<int>(rng() % 4), cv::LINE_AA);
    }
    break;
  }
  case 3: {  // checkerboard
    const int cell = 2 + static_cast<int>(rng() % 60);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        image.at<cv::Vec3b>(y, x) = ((x / cell + y / cell) % 2) ? cv::Vec3b(255, 255, 255) : cv::Vec3b(0, 0, 0);
    break;
  }
  case 4:  // all red, with a few blue and green blobs
    image.setTo(cv::Scalar(0, 0, 255));
    for (int i = 0; i < 6; ++i)
      cv::circle(image, cv::Point(static_cast<int>(rng() % width), static_cast<int>(rng() % height)),
                 1 + static_cast<int>(rng() % std::max(2, width / 8)),
                 i % 2 ? cv::Scalar(255, 0, 0) : cv::Scalar(0, 255, 0), cv::FILLED);
    break;
  default: {  // random coloured shapes on green: near misses for the colour marker
    image.setTo(cv::Scalar(40, 160, 40));
    for (int i = 0; i < 12; ++i)
      cv::circle(image, cv::Point(static_cast<int>(rng() % width), static_cast<int>(rng() % height)),
                 1 + static_cast<int>(rng() % std::max(2, width / 10)),
                 cv::Scalar(rng() % 256, rng() % 256, rng() % 256), cv::FILLED);
    break;
  }
  }
  return image;
}

TEST(DetectorRobustness, RandomAndAdversarialImagesGiveSaneAnswers)
{
  auto detectors = all_detectors();
  ASSERT_FALSE(detectors.empty());
  std::mt19937 rng(2024);
  const int trials = 600;
  for (int trial = 0; trial < trials; ++trial) {
    const int width = 1 + static_cast<int>(rng() % 320);
    const int height = 1 + static_cast<int>(rng() % 240);
    const cv::Mat image = random_image(rng, width, height, trial);
    cv::Mat grey;
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    for (auto &detector : detectors) {
      const std::string what = detector->name() + " trial " + std::to_string(trial);
      expect_sane(answer_of([&] { return detector->detect(image); }, what), image, what);
      expect_sane(answer_of([&] { return detector->detect(grey); }, what + " (grey)"), grey, what + " (grey)");
    }
  }
  std::cout << "checked " << 2 * trials << " random and adversarial images (1x1 to 320x240, colour and grey) on "
            << detectors.size() << " detectors:";
  for (const auto &detector : detectors)
    std::cout << ' ' << detector->name();
  std::cout << '\n';
}

TEST(DetectorRobustness, ExtremeSizesFrom1x1To4000x3000)
{
  auto detectors = all_detectors();
  std::mt19937 rng(7);
  const cv::Size sizes[] = {{1, 1}, {1, 768}, {1024, 1}, {2, 2}, {3, 7}, {4000, 3000}};
  for (const cv::Size &size : sizes) {
    for (int kind = 0; kind < 6; ++kind) {
      if (size.area() > 1000000 && kind > 1)
        continue;  // two kinds suffice for the large frame; it is slow to fill
      const cv::Mat image = random_image(rng, size.width, size.height, kind);
      for (auto &detector : detectors) {
        const std::string what =
            detector->name() + " " + std::to_string(size.width) + "x" + std::to_string(size.height);
        expect_sane(answer_of([&] { return detector->detect(image); }, what), image, what);
      }
    }
  }
}

TEST(DetectorRobustness, TrackingModeWithAPreviousAnswerOutsideTheImage)
{
  auto detectors = all_detectors();
  std::mt19937 rng(3);
  MarkerDetection bogus;
  bogus.found = true;
  bogus.points = {vpImagePoint(-500, -500), vpImagePoint(5000, 5000), vpImagePoint(10, 1e6), vpImagePoint(0, 0)};
  bogus.center = vpImagePoint(-1e6, 1e6);
  for (int trial = 0; trial < 20; ++trial) {
    const cv::Mat image = random_image(rng, 640, 480, trial);
    for (auto &detector : detectors) {
      const std::string what = detector->name() + " tracking, trial " + std::to_string(trial);
      expect_sane(answer_of([&] { return detector->track(image, bogus); }, what), image, what);
    }
  }
}

TEST(DetectorRobustness, EmptyImageIsNotFound)
{
  for (auto &detector : all_detectors())
    EXPECT_FALSE(answer_of([&] { return detector->detect(cv::Mat()); }, detector->name()).found) << detector->name();
}

}  // namespace
}  // namespace vservo
