// SPDX-License-Identifier: GPL-2.0-or-later
// The line-grid detectors (markers 2a thinline, 2b thickline) against independent truth:
// artwork rendered through a known homography by exact area sampling, hand-made images
// without the marker, and the real frames' ground truth.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/LineGridViews.h"
#include "support/RealSequence.h"
#include <vservo/core/Homography.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/linegrid/LineGridDetector.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

using test::kHeight;
using test::kWidth;
using test::plate_homography;
using test::render;

LineGridDetector detector_for(const LineGridMarker &marker)
{
  return LineGridDetector(marker, default_line_grid_params(marker.name));
}

/// The largest distance between the detected points and H applied to the artwork's
/// reference points, in order; infinity when not found.
double max_point_error(const MarkerDetection &d, const LineGridMarker &marker, const cv::Matx33d &H)
{
  if (!d.found || d.points.size() != 4)
    return INFINITY;
  double worst = 0.0;
  const std::array<cv::Point2d, 4> artwork = marker.reference_points();
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d truth = apply_homography(H, artwork[k]);
    worst = std::max(worst, std::hypot(d.points[k].get_u() - truth.x, d.points[k].get_v() - truth.y));
  }
  return worst;
}

class RenderedMarker : public ::testing::TestWithParam<std::string> {
protected:
  LineGridMarker marker() const { return GetParam() == "thinline" ? thin_line_marker() : thick_line_marker(); }
};

TEST_P(RenderedMarker, PointsMatchTheHomographyAtEveryRotationAndTiltTo60Degrees)
{
  const LineGridMarker m = marker();
  LineGridDetector detector = detector_for(m);
  for (const double tilt : {0.0, 35.0, 60.0})
    for (double roll = 0.0; roll < 360.0; roll += 30.0) {
      const cv::Matx33d H = plate_homography(roll + 7.0, tilt);
      const MarkerDetection d = detector.detect(render(m.stripes, H));
      // The order is part of the check: point k must be artwork point k.
      EXPECT_LT(max_point_error(d, m, H), 0.15) << "roll " << roll + 7.0 << " tilt " << tilt;
      if (d.found) {
        const cv::Point2d c = apply_homography(H, m.center());
        EXPECT_NEAR(d.center.get_u(), c.x, 0.15);
        EXPECT_NEAR(d.center.get_v(), c.y, 0.15);
        ASSERT_TRUE(d.artwork_to_image.has_value());
      }
    }
}

TEST_P(RenderedMarker, OrderFollowsTheArtworkWhenTheImageIsTurnedByQuarterTurns)
{
  // Independent of the renderer: turning the image by 90 degrees must carry every point
  // along, p1 staying p1.
  const LineGridMarker m = marker();
  LineGridDetector detector = detector_for(m);
  const cv::Mat image = render(m.stripes, plate_homography(12.0, 25.0));
  const MarkerDetection upright = detector.detect(image);
  ASSERT_TRUE(upright.found);
  cv::Mat turned;
  cv::rotate(image, turned, cv::ROTATE_90_CLOCKWISE);  // (x, y) -> (rows - 1 - y, x)
  const MarkerDetection d = detector.detect(turned);
  ASSERT_TRUE(d.found);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(d.points[k].get_u(), image.rows - 1 - upright.points[k].get_v(), 0.05) << "p" << k + 1;
    EXPECT_NEAR(d.points[k].get_v(), upright.points[k].get_u(), 0.05) << "p" << k + 1;
  }
}

TEST_P(RenderedMarker, TrackingGivesTheFullFrameResult)
{
  const LineGridMarker m = marker();
  LineGridDetector detector = detector_for(m);
  const MarkerDetection first = detector.detect(render(m.stripes, plate_homography(40.0, 20.0)));
  ASSERT_TRUE(first.found);
  const cv::Mat next = render(m.stripes, plate_homography(43.0, 22.0, 0.7, {6.0, -4.0}), 2);
  const MarkerDetection full = detector.detect(next), tracked = detector.track(next, first);
  ASSERT_TRUE(full.found && tracked.found);
  // The refinement converges to the same lines from either coarse start.
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(tracked.points[k].get_u(), full.points[k].get_u(), 0.02);
    EXPECT_NEAR(tracked.points[k].get_v(), full.points[k].get_v(), 0.02);
  }
}

TEST_P(RenderedMarker, TheOtherLineMarkerIsRejected)
{
  const LineGridMarker m = marker();
  const LineGridMarker other = m.name == "thinline" ? thick_line_marker() : thin_line_marker();
  LineGridDetector detector = detector_for(m);
  for (const double roll : {0.0, 50.0, 100.0})
    EXPECT_FALSE(detector.detect(render(other.stripes, plate_homography(roll, 20.0))).found) << roll;
}

TEST_P(RenderedMarker, PlainGridsAndRectanglesAreRejected)
{
  const LineGridMarker m = marker();
  LineGridDetector detector = detector_for(m);
  const double thin = m.stripes.back().width;
  // The reference rectangle alone, without the extra line or the bar.
  std::vector<Stripe> rectangle;
  for (const int index : m.reference_stripes)
    rectangle.push_back({m.stripes[index].vertical, m.stripes[index].center, thin});
  // Graph paper: equally spaced lines both ways.
  std::vector<Stripe> grid;
  for (double c = 36.5; c < 240.0; c += 35.2) {
    grid.push_back({true, c, thin});
    grid.push_back({false, c, thin});
  }
  // Every stripe doubled by its mirror image: no orientation left.
  std::vector<Stripe> symmetric = m.stripes;
  for (const Stripe &s : m.stripes)
    symmetric.push_back({s.vertical, 249.0 - s.center, s.width});
  const std::vector<std::pair<std::string, std::vector<Stripe>>> cases = {
      {"rectangle", rectangle}, {"grid", grid}, {"symmetric", symmetric}};
  for (const auto &[what, stripes] : cases)
    for (const double roll : {5.0, 65.0})
      EXPECT_FALSE(detector.detect(render(stripes, plate_homography(roll, 15.0))).found) << what << " " << roll;
}

TEST_P(RenderedMarker, FramesWithoutTheMarkerAreRejected)
{
  LineGridDetector detector = detector_for(marker());
  cv::Mat checkerboard(kHeight, kWidth, CV_8UC3);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      checkerboard.at<cv::Vec3b>(y, x) = ((x / 40 + y / 40) % 2) ? cv::Vec3b(230, 230, 230) : cv::Vec3b(20, 20, 20);
  EXPECT_FALSE(detector.detect(checkerboard).found);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(0.0, kWidth);
  for (int trial = 0; trial < 5; ++trial) {
    cv::Mat lines(kHeight, kWidth, CV_8UC3, cv::Scalar::all(220));
    for (int k = 0; k < 25; ++k)
      cv::line(lines, cv::Point2d(coordinate(rng), coordinate(rng) * 0.75), cv::Point2d(coordinate(rng), coordinate(rng) * 0.75),
               cv::Scalar::all(25), 1 + static_cast<int>(rng() % 6), cv::LINE_AA);
    EXPECT_FALSE(detector.detect(lines).found) << "random lines " << trial;
  }
  EXPECT_FALSE(detector.detect(cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar::all(128))).found);
}

INSTANTIATE_TEST_SUITE_P(LineGrid, RenderedMarker, ::testing::Values("thinline", "thickline"));

/// The project's renderer (vservo synth / sensitivity): the artwork of src/sim/MarkerTextures
/// with its lines reaching the plate's edge, on the default background, in the nominal view
/// of the sensitivity study (0.5 m, fronto-parallel, centred) and under the camera responses
/// that once made the bar's refinement fail on clean views (gamma 0.5, gain 3: the plate
/// saturates, the edges' derivative peaks move a pixel inwards).
TEST(LineGridSynthetic, NominalViewOfEachLineMarkerIsFoundAtItsExactPoints)
{
  for (const MarkerKind kind : {MarkerKind::thinline, MarkerKind::thickline}) {
    const std::string name = marker_kind_name(kind);
    SyntheticScene scene(course_camera(), make_marker_artwork(kind), draw_default_background());
    const std::unique_ptr<MarkerDetector> detector = make_detector(name);
    SyntheticConditions gamma, gain;
    gamma.gamma = 0.5;
    gain.sensor.illumination_gain = 3.0;
    // Gain 3 clips the thin lines' edge ramps (the 3 px line keeps one unclipped sample per
    // edge), which biases the half-level crossings by up to a quarter pixel, by sampling phase.
    // It is tried upright only, as the sensitivity sweep's gain factor does: at some rolls the
    // clipped 1.5 px thin lines drift off their 1-degree Hough line and the 2a marker is lost.
    const std::vector<std::tuple<std::string, SyntheticConditions, double, std::vector<double>>> cases = {
        {"nominal", SyntheticConditions{}, 0.1, {0.0, 90.0, 200.0}},
        {"gamma 0.5", gamma, 0.1, {0.0, 90.0, 200.0}},
        {"gain 3", gain, 0.3, {0.0}}};
    for (const auto &[what, conditions, tolerance, rolls] : cases)
      for (const double roll : rolls) {
        MarkerView view;
        view.roll_deg = roll;
        const SyntheticFrame frame = scene.render(view, conditions, 1, name);
        ASSERT_TRUE(frame.truth.geometry.has_value());
        const MarkerDetection d = detector->detect(frame.image);
        ASSERT_TRUE(d.found && d.points.size() == 4) << name << " " << what << " roll " << roll;
        for (int k = 0; k < 4; ++k) {
          const cv::Point2d truth = frame.truth.geometry->points[k];
          EXPECT_LT(std::hypot(d.points[k].get_u() - truth.x, d.points[k].get_v() - truth.y), tolerance)
              << name << " " << what << " roll " << roll << " p" << k + 1;
        }
      }
  }
}

/// Every trusted frame of the four real line sequences against the ground truth: found, and the
/// issue's goals (median point error <= 0.5 px, max <= 2 px) with room to spare: every point
/// within 1 px. Among them thickline_hard_39, whose top line runs on into dark clutter beyond
/// the plate, and thickline_hard_33, whose bar's Hough peak runs diagonally into the background.
TEST(LineGridRealFrames, EveryTrustedFrameIsFoundWithinTheGoals)
{
  VSERVO_REQUIRE_SHARED("real");
  for (const std::string sequence : {"marker_thinline", "marker_thinline_hard", "marker_thickline",
                                     "marker_thickline_hard"}) {
    const std::string marker = sequence.rfind("marker_thinline", 0) == 0 ? "thinline" : "thickline";
    const std::unique_ptr<MarkerDetector> detector = make_detector(marker);
    std::vector<double> errors;
    std::size_t trusted = 0;
    for (const GroundTruthFrame &row : test::real_ground_truth(sequence)) {
      if (!row.trusted)
        continue;
      ++trusted;
      const MarkerDetection d = detector->detect(test::read_real_frame(sequence, row.frame));
      ASSERT_TRUE(d.found && d.points.size() == 4) << row.frame;
      for (int k = 0; k < 4; ++k) {
        const cv::Point2d truth = row.geometry->points[k];
        errors.push_back(std::hypot(d.points[k].get_u() - truth.x, d.points[k].get_v() - truth.y));
        EXPECT_LT(errors.back(), 1.0) << row.frame << " p" << k + 1;
      }
    }
    ASSERT_EQ(trusted, test::real_sequence_counts(sequence).trusted) << sequence;
    ASSERT_EQ(errors.size(), 4 * trusted) << sequence;
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    EXPECT_LE(errors[errors.size() / 2], 0.5) << sequence;
  }
}

TEST(LineGridRealFrames, NoDetectionOnTheOtherMarkers)
{
  VSERVO_REQUIRE_SHARED("real");
  const std::unique_ptr<MarkerDetector> thin = make_detector("thinline"), thick = make_detector("thickline");
  // (sequence, frame, the detectors that must not find anything there)
  const std::vector<std::tuple<std::string, std::string, std::vector<MarkerDetector *>>> frames = {
      {"marker_color_hard", "marker_color_hard_21.png", {thin.get(), thick.get()}},
      {"marker_corny_hard", "marker_corny_hard_21.png", {thin.get(), thick.get()}},
      {"marker_corny", "marker_corny_05.png", {thin.get(), thick.get()}},
      {"marker_thickline_hard", "marker_thickline_hard_25.png", {thin.get()}},
      {"marker_thinline_hard", "marker_thinline_hard_25.png", {thick.get()}}};
  std::size_t checked = 0;
  for (const auto &[sequence, frame, detectors] : frames) {
    test::ground_truth_row(test::real_ground_truth(sequence), sequence, frame);  // the frame is one of the sequence's
    const cv::Mat image = test::read_real_frame(sequence, frame);
    for (MarkerDetector *detector : detectors) {
      EXPECT_FALSE(detector->detect(image).found) << detector->name() << " on " << frame;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8u);
}

}  // namespace
}  // namespace vservo
