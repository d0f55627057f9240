// SPDX-License-Identifier: GPL-2.0-or-later
// Property tests: every registered detector, on random and adversarial images and on its
// marker under stress (cut by the image border, tiny, steeply tilted, occluded, noisy), never
// crashes and never reports a point that is non-finite or outside the image; and the stressed
// markers and the fuzz corpus's markers are found often enough that found answers are checked.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "support/SharedData.h"
#include <vservo/features/DetectorFactory.h>
#include "fuzz/FuzzImage.h"
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/synth/SyntheticScene.h>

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
  ASSERT_EQ(result.points.size(), 4u) << what;
  // A point may lie outside the image (a plate partly out of view) when `inside` says so.
  for (std::size_t k = 0; k < result.points.size(); ++k) {
    const vpImagePoint &p = result.points[k];
    ASSERT_TRUE(std::isfinite(p.get_u()) && std::isfinite(p.get_v())) << what;
    EXPECT_EQ(result.inside[k], in_image({p.get_u(), p.get_v()}, image.size()))
        << what << ": point (" << p.get_u() << ", " << p.get_v() << ") in a " << image.cols << "x" << image.rows
        << " image";
  }
  EXPECT_TRUE(std::any_of(result.inside.begin(), result.inside.end(), [](bool in) { return in; })) << what;
  EXPECT_TRUE(std::isfinite(result.center.get_u()) && std::isfinite(result.center.get_v())) << what;
}

std::vector<std::unique_ptr<MarkerDetector>> all_detectors()
{
  std::vector<std::unique_ptr<MarkerDetector>> detectors;
  for (const std::string &name : marker_kind_names())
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

/// One view of a marker under one kind of stress.
struct StressedView {
  std::string stress;
  MarkerView view;
  SyntheticConditions conditions;
};

/// A polygon over the part of the plate near `at` (0..1 along p1->p2 and p1->p4), `size` of
/// the plate's side across, from the view's exact ground truth.
Occluder occluder_over(const SyntheticScene &scene, const MarkerView &view, cv::Point2d at, double size)
{
  const std::array<cv::Point2d, 4> p = scene.ground_truth(view, "f.png").geometry->points;
  const auto on_plate = [&](double a, double b) { return p[0] + a * (p[1] - p[0]) + b * (p[3] - p[0]); };
  const double h = size / 2;
  return {{on_plate(at.x - h, at.y - h), on_plate(at.x + h, at.y - h), on_plate(at.x + h, at.y + h),
           on_plate(at.x - h, at.y + h)}};
}

/// Three to five views per kind of stress, from mild to where detectors give up.
std::vector<StressedView> stressed_views(const SyntheticScene &scene)
{
  std::vector<StressedView> views;
  const auto add = [&](const std::string &stress, const MarkerView &view, const SyntheticConditions &conditions = {}) {
    views.push_back({stress, view, conditions});
  };
  for (const cv::Point2d centre : {cv::Point2d(140, 384), cv::Point2d(100, 384), cv::Point2d(924, 700),
                                   cv::Point2d(512, 60)}) {
    MarkerView view;
    view.distance_m = 0.8;
    view.centre_px = centre;
    view.roll_deg = 10;
    add("cut by the border", view);
  }
  for (const double distance : {1.6, 2.2, 3.0}) {
    MarkerView view;
    view.distance_m = distance;
    view.roll_deg = 25;
    add("tiny", view);
  }
  for (const auto &[tilt_x, tilt_y] : {std::pair(60.0, 0.0), std::pair(70.0, 0.0), std::pair(0.0, 65.0),
                                       std::pair(50.0, 50.0)}) {
    MarkerView view;
    view.distance_m = 0.6;
    view.tilt_x_deg = tilt_x;
    view.tilt_y_deg = tilt_y;
    add("steeply tilted", view);
  }
  for (const auto &[at, size] : {std::pair(cv::Point2d(0.5, 0.5), 0.12), std::pair(cv::Point2d(0.5, 0.9), 0.2),
                                 std::pair(cv::Point2d(1.0, 1.0), 0.3)}) {
    MarkerView view;
    view.roll_deg = 15;
    SyntheticConditions conditions;
    conditions.occluders.push_back(occluder_over(scene, view, at, size));
    add("partly occluded", view, conditions);
  }
  for (const auto &[sigma, blur, jpeg] : {std::tuple(15.0, 0.0, 0), std::tuple(30.0, 1.0, 0), std::tuple(20.0, 1.5, 20),
                                          std::tuple(50.0, 0.0, 0)}) {
    MarkerView view;
    view.roll_deg = 35;
    view.tilt_x_deg = 20;
    SyntheticConditions conditions;
    conditions.sensor.noise_sigma = sigma;
    conditions.sensor.blur_sigma_px = blur;
    conditions.jpeg_quality = jpeg;
    add("noisy", view, conditions);
  }
  return views;
}

TEST(DetectorRobustness, MarkersUnderStressAreOftenFoundAndTheirPointsWhereInsideSays)
{
  std::map<std::string, int> found_by_stress;
  int views = 0, found = 0;
  std::uint64_t frame_index = 0;
  for (const std::string &name : marker_kind_names()) {
    SyntheticScene scene(course_camera(), make_marker_artwork(parse_marker_kind(name)), draw_default_background());
    const std::unique_ptr<MarkerDetector> detector = make_detector(name);
    int found_here = 0;
    for (const StressedView &stressed : stressed_views(scene)) {
      const SyntheticFrame frame = scene.render(stressed.view, stressed.conditions, ++frame_index, "f.png");
      const std::string what = name + ", " + stressed.stress + " (view " + std::to_string(frame_index) + ")";
      const MarkerDetection d = answer_of([&] { return detector->detect(frame.image); }, what);
      expect_sane(d, frame.image, what);
      ++views;
      found_here += d.found;
      found_by_stress[stressed.stress] += d.found;
    }
    EXPECT_GE(found_here, 6) << name << ": too few stressed views found to check found answers";
    found += found_here;
  }
  for (const auto &[stress, count] : found_by_stress)
    EXPECT_GE(count, 3) << stress << ": found on too few views to check found answers";
  std::cout << "checked " << views << " views of the five markers under stress (cut by the border, tiny, steeply "
            << "tilted, occluded, noisy): " << found << " found, every point finite and where `inside` says\n";
}

/// The fuzz corpus of the detectors (tests/fuzz/corpus/detectors): its marker inputs are found
/// by their marker's detector, so the fuzz target's mutations start from found answers.
TEST(DetectorRobustness, FuzzCorpusHoldsFindableMarkersUnderStress)
{
  auto detectors = all_detectors();
  const std::vector<std::string> kinds = marker_kind_names();
  std::map<std::string, int> found_by_marker;
  int inputs = 0;
  for (const auto &entry : std::filesystem::directory_iterator(test::source_dir() / "tests/fuzz/corpus/detectors")) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const cv::Mat image = fuzz::image_from(bytes.data(), bytes.size());
    const int marker = fuzz::marker_of(bytes.data(), bytes.size());
    ++inputs;
    for (auto &detector : detectors) {
      const std::string what = detector->name() + " on " + entry.path().filename().string();
      const MarkerDetection d = answer_of([&] { return detector->detect(image); }, what);
      expect_sane(d, image, what);
      if (marker >= 0 && detector->name() == kinds.at(marker))
        found_by_marker[detector->name()] += d.found;
    }
  }
  EXPECT_GE(inputs, 30);
  for (const std::string &name : kinds)
    EXPECT_GE(found_by_marker[name], 2) << "too few inputs of the corpus show a " << name << " marker its detector finds";
}

TEST(DetectorRobustness, EmptyImageIsNotFound)
{
  for (auto &detector : all_detectors())
    EXPECT_FALSE(answer_of([&] { return detector->detect(cv::Mat()); }, detector->name()).found) << detector->name();
}

}  // namespace
}  // namespace vservo
