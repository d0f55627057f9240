// SPDX-License-Identifier: GPL-2.0-or-later
// The colour-marker detector against independent truth: synthetic frames warped through a known
// homography, and the real frames' ground truth.

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/ColorMarkerColours.h"
#include "support/RealSequence.h"
#include <vservo/features/color/ColorMarkerDetector.h>
#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/features/color/ColorSegmentation.h>
#include <vservo/features/color/DiscCentre.h>
#include <vservo/io/GroundTruth.h>

namespace vservo {
namespace {

namespace cm = color_marker;

using test::kBlue;
using test::kFoam;
using test::kPlate;
using test::kRed;

/// Marker 1's artwork: plate and the printed circles (radius kDiscRadius at kArtworkPoints),
/// anti-aliased by drawing at 16x and averaging down, so each pixel holds its exact coverage.
cv::Mat color_artwork(int size = 250)
{
  const int s = 16;
  cv::Mat big(size * s, size * s, CV_8UC3, kPlate);
  for (int k = 0; k < 4; ++k) {
    // Artwork pixel centres are integers: pixel (0,0) spans [-0.5, 0.5], hence the +0.5.
    const cv::Point2d c = (cm::kArtworkPoints[k] + cv::Point2d(0.5, 0.5)) * s;
    cv::circle(big, cv::Point(cvRound(c.x * 16), cvRound(c.y * 16)), cvRound(cm::kDiscRadius * s * 16),
               k == 0 ? kRed : kBlue, cv::FILLED, cv::LINE_8, 4);
  }
  cv::Mat art;
  cv::resize(big, art, cv::Size(size, size), 0, 0, cv::INTER_AREA);
  return art;
}

/// The artwork warped into a 1024x768 frame of foam colour through H (artwork -> image).
cv::Mat render(const cv::Mat &artwork, const cv::Matx33d &H)
{
  cv::Mat frame(768, 1024, CV_8UC3, kFoam);
  cv::warpPerspective(artwork, frame, cv::Mat(H), frame.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  return frame;
}

/// A homography of a plate seen obliquely: artwork scaled by `scale`, rotated by `degrees`
/// about its centre, with perspective terms, centred near (cx, cy).
cv::Matx33d view(double degrees, double scale, double px, double py, double cx = 512, double cy = 384)
{
  const double a = degrees * CV_PI / 180.0;
  const cv::Matx33d to_centre(1, 0, -124.5, 0, 1, -124.5, 0, 0, 1);
  const cv::Matx33d rotate(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1);
  const cv::Matx33d perspective(1, 0, 0, 0, 1, 0, px, py, 1);
  const cv::Matx33d place(scale, 0, cx, 0, scale, cy, 0, 0, 1);
  cv::Matx33d H = place * perspective * rotate * to_centre;
  return H * (1.0 / H(2, 2));
}

double max_error(const MarkerDetection &d, const cv::Matx33d &H)
{
  double worst = 0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d truth = cm::apply(H, cm::kArtworkPoints[k]);
    worst = std::max(worst, std::hypot(d.points[k].get_u() - truth.x, d.points[k].get_v() - truth.y));
  }
  return worst;
}

TEST(ColorMarkerDetector, FindsAllFourRotationsWithRedAsP1)
{
  const cv::Mat artwork = color_artwork();
  ColorMarkerDetector detector;
  for (const double degrees : {0.0, 90.0, 180.0, 270.0, 33.0}) {
    const cv::Matx33d H = view(degrees, 1.4, 2e-4, -1e-4);
    const MarkerDetection d = detector.detect(render(artwork, H));
    ASSERT_TRUE(d.found) << degrees;
    EXPECT_LT(max_error(d, H), 0.1) << degrees;
    ASSERT_TRUE(d.artwork_to_image);
  }
}

TEST(ColorMarkerDetector, AMirroredPlateComesOutClockwiseAsARotatedOne)
{
  // The colour layout is symmetric about the red-p3 diagonal, so a mirrored plate looks like a
  // rotated one; what must hold is that the answer is in the clockwise reference order.
  cv::Mat mirrored;
  cv::flip(color_artwork(), mirrored, 1);
  const MarkerDetection d = ColorMarkerDetector().detect(render(mirrored, view(10, 1.3, 1e-4, 1e-4)));
  ASSERT_TRUE(d.found);
  const auto at = [&](int k) { return cv::Point2d(d.points[k].get_u(), d.points[k].get_v()); };
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d a = at((k + 1) % 4) - at(k), b = at((k + 2) % 4) - at((k + 1) % 4);
    EXPECT_GT(a.x * b.y - a.y * b.x, 0.0) << "turn at p" << (k + 2) % 4 + 1 << " is not clockwise";
  }
}

TEST(ColorMarkerDetector, PerspectiveCorrectionGivesProjectedCircleCentres)
{
  // Strong perspective: disc centroids are ~0.5-1 px from the projected centres.
  const cv::Matx33d H = view(20, 1.6, 1.6e-3, 0.9e-3, 480, 380);
  const cv::Mat frame = render(color_artwork(), H);
  ColorMarkerParams uncorrected;
  uncorrected.perspective_correction = false;
  const MarkerDetection raw = ColorMarkerDetector(uncorrected).detect(frame);
  const MarkerDetection corrected = ColorMarkerDetector().detect(frame);
  ASSERT_TRUE(raw.found);
  ASSERT_TRUE(corrected.found);
  EXPECT_GT(max_error(raw, H), 0.3) << "the test view is not oblique enough to show the bias";
  EXPECT_LT(max_error(corrected, H), 0.08);
}

TEST(ColorMarkerDetector, TrackingModeGivesTheFullFrameResult)
{
  const cv::Mat artwork = color_artwork();
  ColorMarkerDetector detector;
  const cv::Mat first = render(artwork, view(15, 1.3, 2e-4, 1e-4, 500, 380));
  const cv::Mat second = render(artwork, view(18, 1.3, 2e-4, 1e-4, 517, 371));
  const MarkerDetection previous = detector.detect(first);
  ASSERT_TRUE(previous.found);
  const MarkerDetection full = detector.detect(second);
  const MarkerDetection tracked = detector.track(second, previous);
  ASSERT_TRUE(full.found);
  ASSERT_TRUE(tracked.found);
  // Equal to rounding: the region's result is shifted back into frame coordinates.
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(tracked.points[k].get_u(), full.points[k].get_u(), 1e-9);
    EXPECT_NEAR(tracked.points[k].get_v(), full.points[k].get_v(), 1e-9);
  }
  // Lost marker (previous far away): the fall-back to the full frame finds it.
  MarkerDetection elsewhere = previous;
  for (vpImagePoint &p : elsewhere.points)
    p.set_u(p.get_u() - 380);
  elsewhere.center.set_u(elsewhere.center.get_u() - 380);
  const MarkerDetection recovered = detector.track(second, elsewhere);
  ASSERT_TRUE(recovered.found);
  EXPECT_NEAR(recovered.points[0].get_u(), full.points[0].get_u(), 1e-9);
}

TEST(ColorMarkerDetector, NothingToFindIsNotFound)
{
  ColorMarkerDetector detector;
  EXPECT_FALSE(detector.detect(cv::Mat(768, 1024, CV_8UC3, kFoam)).found);
  EXPECT_FALSE(detector.detect(cv::Mat(768, 1024, CV_8UC1, cv::Scalar(90))).found) << "grey image";
  EXPECT_FALSE(detector.detect(cv::Mat(5, 5, CV_8UC3, kPlate)).found);
  // Three discs only (one hidden by foam colour).
  cv::Mat frame = render(color_artwork(), view(0, 1.4, 0, 0));
  const cv::Point2d hidden = cm::apply(view(0, 1.4, 0, 0), cm::kArtworkPoints[2]);
  cv::circle(frame, cv::Point(hidden), 60, kPlate, cv::FILLED);
  EXPECT_FALSE(detector.detect(frame).found);
}

TEST(ColorMarkerDetector, ADiscPartlyHiddenGivesNotFoundRatherThanAPointOff)
{
  // A light-blue card over a fifth of one disc at a time (inside the plate ring): that disc's
  // centroid moves about a sixth of its radius towards its visible part. Even without the
  // area-spread check the disc disagrees with the other three (the model residual): not found,
  // or found from the others, never with that point off.
  const cv::Matx33d H = view(12, 1.4, 1e-4, -1e-4);
  ColorMarkerParams unchecked;
  unchecked.max_area_spread = 100.0;
  double largest_shift = 0.0;
  for (int k = 0; k < 4; ++k) {
    cv::Mat frame = render(color_artwork(), H);
    const cv::Point2d c = cm::apply(H, cm::kArtworkPoints[k]);
    const double r = cm::kDiscRadius * 1.4;
    cv::rectangle(frame, cv::Point2d(c.x + 0.3 * r, c.y - 0.6 * r), cv::Point2d(c.x + 1.1 * r, c.y + 0.6 * r),
                  cv::Scalar(230, 220, 120), cv::FILLED);
    for (const ColorMarkerParams &params : {ColorMarkerParams(), unchecked}) {
      const MarkerDetection d = ColorMarkerDetector(params).detect(frame);
      EXPECT_TRUE(!d.found || max_error(d, H) < 1.0) << "disc " << k << ": " << max_error(d, H);
      EXPECT_TRUE(d.found || !d.reason.empty());
    }
    for (const DiscBlob &blob : find_disc_blobs(frame, unchecked))
      if (cv::norm(blob.centre - c) < r)
        if (const std::optional<DiscBlob> disc = refine_disc(frame, blob, unchecked))
          largest_shift = std::max(largest_shift, cv::norm(disc->centre - c));
  }
  EXPECT_GT(largest_shift, 3.0) << "the occluders must be large enough to move a disc's centroid";
}

// Real frames: a few of each colour sequence against the ground truth, every frame tracked
// and detected in full, and frames of the other markers, which must not produce a detection.
TEST(ColorMarkerRealFrames, MatchTheGroundTruth)
{
  VSERVO_REQUIRE_SHARED("real");
  const std::vector<std::pair<std::string, std::string>> frames = {{"marker_color", "marker_color_01.png"},
                                                                   {"marker_color", "marker_color_23.png"},
                                                                   {"marker_color_hard", "marker_color_hard_21.png"},
                                                                   {"marker_color_hard", "marker_color_hard_49.png"}};
  ColorMarkerDetector detector;
  std::size_t checked = 0;
  for (const auto &[sequence, frame] : frames) {
    const GroundTruthFrame truth = test::ground_truth_row(test::real_ground_truth(sequence), sequence, frame);
    ASSERT_TRUE(truth.trusted && truth.geometry) << frame;
    const MarkerDetection d = detector.detect(test::read_real_frame(sequence, frame));
    ASSERT_TRUE(d.found) << frame;
    for (int k = 0; k < 4; ++k)
      EXPECT_LT(std::hypot(d.points[k].get_u() - truth.geometry->points[k].x,
                           d.points[k].get_v() - truth.geometry->points[k].y),
                0.3)
          << frame << " p" << k + 1;
    ++checked;
  }
  EXPECT_EQ(checked, frames.size());
}

TEST(ColorMarkerRealFrames, TrackingFromThePreviousFrameGivesTheFullFrameResult)
{
  VSERVO_REQUIRE_SHARED("real");
  ColorMarkerDetector detector;
  for (const std::string sequence : {"marker_color", "marker_color_hard"}) {
    std::size_t frames = 0, found = 0;
    MarkerDetection previous;
    for (const GroundTruthFrame &truth : test::real_ground_truth(sequence)) {
      const cv::Mat frame = test::read_real_frame(sequence, truth.frame);
      const MarkerDetection full = detector.detect(frame), tracked = detector.track(frame, previous);
      ++frames;
      found += full.found;
      ASSERT_EQ(full.found, tracked.found) << truth.frame;
      for (std::size_t k = 0; k < full.points.size(); ++k) {
        EXPECT_NEAR(tracked.points[k].get_u(), full.points[k].get_u(), 1e-9) << truth.frame;
        EXPECT_NEAR(tracked.points[k].get_v(), full.points[k].get_v(), 1e-9) << truth.frame;
      }
      previous = tracked;
    }
    // Every frame of the colour sequences is trusted and found: the comparison is never found against found.
    EXPECT_EQ(frames, test::real_sequence_counts(sequence).frames) << sequence;
    EXPECT_EQ(found, test::real_sequence_counts(sequence).trusted) << sequence;
  }
}

TEST(ColorMarkerRealFrames, NoDetectionOnTheOtherMarkers)
{
  VSERVO_REQUIRE_SHARED("real");
  const std::vector<std::pair<std::string, std::string>> frames = {
      {"marker_corny_hard", "marker_corny_hard_21.png"},
      {"marker_thinline_hard", "marker_thinline_hard_01.png"},
      {"marker_thickline", "marker_thickline_01.png"},
      {"marker_thickline_hard", "marker_thickline_hard_25.png"}};
  ColorMarkerDetector detector;
  std::size_t checked = 0;
  for (const auto &[sequence, frame] : frames) {
    test::ground_truth_row(test::real_ground_truth(sequence), sequence, frame);  // the frame is one of the sequence's
    EXPECT_FALSE(detector.detect(test::read_real_frame(sequence, frame)).found) << frame;
    ++checked;
  }
  EXPECT_EQ(checked, frames.size());
}

}  // namespace
}  // namespace vservo
