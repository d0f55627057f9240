// SPDX-License-Identifier: GPL-2.0-or-later
// The textured-picture detector against exact truth: the project's renderer (SyntheticScene:
// the Klimt plate and a background plane, vpImageSimulator) at tilts to 60 degrees and
// scales 0.3 to 3, frames without the marker, tracking from a neighbouring view, and the
// real frames' ground truth.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>

#include "support/RealSequence.h"
#include "support/ShippedConfig.h"
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/texture/TextureMarkerDetector.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/ClutterBackground.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

/// A fronto-parallel plate `scale` times the course artwork's 250 px wide in the image
/// (f = 823 px, plate 0.25 m), rolled by `roll_deg` and tilted by `tilt_deg` about the
/// camera's x axis (`about_y` false) or y axis.
MarkerView view(double scale, double tilt_deg, bool about_y, double roll_deg = 20.0)
{
  MarkerView v;
  v.distance_m = 823.0 * 0.25 / (kArtworkSizePx * scale);
  v.roll_deg = roll_deg;
  (about_y ? v.tilt_y_deg : v.tilt_x_deg) = tilt_deg;
  return v;
}

/// Largest distance of p1..p4 and c from the ground truth (pixels).
double worst_error(const MarkerDetection &d, const GroundTruthGeometry &truth)
{
  double worst = std::hypot(d.center.get_u() - truth.center.x, d.center.get_v() - truth.center.y);
  for (std::size_t k = 0; k < 4; ++k)
    worst = std::max(worst, std::hypot(d.points[k].get_u() - truth.points[k].x, d.points[k].get_v() - truth.points[k].y));
  return worst;
}

cv::Mat to_bgr(const vpImage<vpRGBa> &image)
{
  cv::Mat bgr;
  vpImageConvert::convert(image, bgr);
  return bgr;
}

SyntheticScene klimt_scene() { return SyntheticScene(course_camera(), make_marker_artwork(MarkerKind::texture), draw_default_background()); }

TextureMarkerDetector klimt_detector(const TextureMarkerParams &params = {})
{
  return TextureMarkerDetector(read_texture_reference(default_texture_reference()), params);
}

/// Where the default settings must find the plate (the envelope measured on these views, see
/// docs/texture_marker.md): tilts to 30 degrees from scale 0.5 up, to 50 from 0.75, to 60 from 0.75 to
/// 1.5 (the retry's tilted views of the artwork).
bool inside_envelope(double scale, double tilt_deg)
{
  return (scale >= 0.5 && tilt_deg <= 30.0) || (scale >= 0.75 && tilt_deg <= 50.0) ||
         (scale >= 0.75 && scale <= 1.5 && tilt_deg <= 60.0);
}

TEST(TextureMarker, RenderedViewsGiveThePointsThroughTheHomography)
{
  SyntheticScene scene = klimt_scene();
  TextureMarkerDetector detector = klimt_detector();
  int required = 0, found_outside = 0;
  std::uint64_t frame_index = 0;
  for (const double scale : {0.3, 0.4, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0}) {
    for (const double tilt : {0.0, 30.0, 45.0, 50.0, 60.0}) {
      for (const bool about_y : {false, true}) {
        // The largest plates fit the image only upright.
        const MarkerView v = view(scale, tilt, about_y, scale >= 2.5 ? 0.0 : 20.0);
        const SyntheticFrame frame = scene.render(v, {}, ++frame_index, "f.png");
        if (!frame.truth.visible)
          continue;
        const MarkerDetection d = detector.detect(frame.image);
        SCOPED_TRACE("scale " + std::to_string(scale) + " tilt " + std::to_string(tilt) + (about_y ? " about y" : " about x"));
        if (inside_envelope(scale, tilt)) {
          ++required;
          EXPECT_TRUE(d.found);
        } else if (d.found) {
          ++found_outside;
        }
        if (!d.found)
          continue;
        ASSERT_EQ(d.points.size(), 4u);
        ASSERT_TRUE(d.artwork_to_image);
        // Not finding is a valid answer outside the envelope; a wrong answer never is.
        EXPECT_LT(worst_error(d, *frame.truth.geometry), 0.5);
      }
    }
  }
  EXPECT_GE(required, 44);  // the views of the grid inside the envelope that fit the image
  // A few views beyond the envelope are found too (not required): 45 degrees at scale 0.5
  // about x, 60 at scale 2 about x.
  EXPECT_GE(found_outside, 1);
}

/// Plates smaller than half the artwork need the retry at full resolution (retry_scale 1).
TEST(TextureMarker, SmallPlatesAreFoundWithTheFullResolutionRetry)
{
  SyntheticScene scene = klimt_scene();
  TextureMarkerParams params;
  params.retry_scale = 1.0;
  TextureMarkerDetector detector = klimt_detector(params);
  std::uint64_t frame_index = 100;
  for (const double scale : {0.35, 0.4}) {
    for (const bool about_y : {false, true}) {
      const SyntheticFrame frame = scene.render(view(scale, 0.0, about_y), {}, ++frame_index, "f.png");
      const MarkerDetection d = detector.detect(frame.image);
      ASSERT_TRUE(d.found) << "scale " << scale;
      EXPECT_LT(worst_error(d, *frame.truth.geometry), 0.5) << "scale " << scale;
    }
  }
}

TEST(TextureMarker, FramesWithoutTheMarkerAreNotFound)
{
  TextureMarkerDetector detector = klimt_detector();
  // The backgrounds alone: smooth clutter, and the cluttered one (checkerboards, discs, lines).
  for (const vpImage<vpRGBa> &background : {draw_default_background(), draw_cluttered_background(3)}) {
    cv::Mat frame;
    cv::resize(to_bgr(background), frame, cv::Size(1024, 768), 0, 0, cv::INTER_AREA);
    EXPECT_FALSE(detector.detect(frame).found);
  }
  // Another textured picture on the plate: keypoints galore, none of them the marker's.
  // visp-images-data is a required dependency (make deps): its absence is a failure, not a skip.
  const std::string solvay = "/usr/share/visp-images-data/ViSP-images/Solvay/Solvay_conference_1927_Version2_640x440.png";
  ASSERT_TRUE(std::filesystem::is_regular_file(solvay)) << "visp-images-data not installed: " << solvay;
  SyntheticScene other(course_camera(), make_marker_artwork(MarkerKind::texture, solvay), draw_cluttered_background(5));
  EXPECT_FALSE(detector.detect(other.render(view(1.2, 20, false), {}, 7, "f.png").image).found);
  EXPECT_FALSE(detector.detect(cv::Mat(768, 1024, CV_8UC3, cv::Scalar(128, 128, 128))).found);
}

/// How the closed loop nears losing the plate: corners leave the image. While at least half of
/// the plate is in view, full detection and tracking from the previous view give all four
/// points from the homography, `inside` marking those in the image; further out, not found.
TEST(TextureMarker, APlatePartlyOutsideTheImageGivesItsPointsUntilHalfOfItLeaves)
{
  SyntheticScene scene = klimt_scene();
  TextureMarkerDetector detector = klimt_detector();
  MarkerView inside = view(1.0, 20, true);
  inside.centre_px = cv::Point2d(1024 - 200, 384);
  const SyntheticFrame first = scene.render(inside, {}, 1, "a.png");
  ASSERT_TRUE(first.truth.visible);
  const MarkerDetection previous = detector.detect(first.image);
  ASSERT_TRUE(previous.found);
  EXPECT_LT(worst_error(previous, *first.truth.geometry), 0.5);
  for (const double shift : {60.0, 120.0}) {
    MarkerView outside = inside;
    outside.centre_px.x += shift;
    const SyntheticFrame frame = scene.render(outside, {}, 2, "b.png");
    ASSERT_FALSE(frame.truth.visible) << "shift " << shift;
    for (const MarkerDetection &d : {detector.detect(frame.image), detector.track(frame.image, previous)}) {
      ASSERT_TRUE(d.found) << "shift " << shift << ": " << d.reason;
      EXPECT_LT(worst_error(d, *frame.truth.geometry), 1.0) << "shift " << shift;
      for (int k = 0; k < 4; ++k)
        EXPECT_EQ(d.inside[k], frame.truth.geometry->points[k].x <= 1023) << "shift " << shift << ", point " << k + 1;
    }
  }
  MarkerView out = inside;
  out.centre_px.x = 1024 + 40;  // less than half of the plate in view
  const MarkerDetection gone = detector.detect(scene.render(out, {}, 3, "c.png").image);
  EXPECT_FALSE(gone.found);
  EXPECT_FALSE(gone.reason.empty());
}

TEST(TextureMarker, TrackingFollowsAMoveAndAgreesWithFullDetection)
{
  SyntheticScene scene = klimt_scene();
  TextureMarkerDetector detector = klimt_detector();
  MarkerView start = view(1.0, 30, false);
  const MarkerDetection first = detector.detect(scene.render(start, {}, 1, "a.png").image);
  ASSERT_TRUE(first.found);
  // The marker moves by about 20 pixels and turns a little: tracking must follow.
  MarkerView moved = start;
  moved.centre_px += cv::Point2d(15, -12);
  moved.distance_m *= 0.95;
  moved.tilt_x_deg = 33;
  moved.roll_deg += 3;
  const SyntheticFrame frame = scene.render(moved, {}, 2, "b.png");
  const MarkerDetection tracked = detector.track(frame.image, first);
  const MarkerDetection detected = detector.detect(frame.image);
  ASSERT_TRUE(tracked.found);
  ASSERT_TRUE(detected.found);
  EXPECT_LT(worst_error(tracked, *frame.truth.geometry), 0.35);
  for (int k = 0; k < 4; ++k)
    EXPECT_LT(std::hypot(tracked.points[k].get_u() - detected.points[k].get_u(),
                         tracked.points[k].get_v() - detected.points[k].get_v()),
              0.1);
  // A previous answer far from the marker: tracking falls back to full detection.
  MarkerDetection far = first;
  const cv::Matx33d shift(1, 0, -300, 0, 1, 200, 0, 0, 1);
  far.artwork_to_image = shift * *first.artwork_to_image;
  const MarkerDetection recovered = detector.track(frame.image, far);
  ASSERT_TRUE(recovered.found);
  EXPECT_LT(worst_error(recovered, *frame.truth.geometry), 0.35);
}

TEST(TextureMarker, ParametersFromYamlAndOverrides)
{
  test::expect_every_parameter_in_shipped_config("texture", "texture/TextureMarkerParams");
  EXPECT_TRUE(load_texture_marker_params(std::string(VSERVO_SOURCE_DIR) + "/data/config/texture.yml") ==
              TextureMarkerParams{});
  const TextureMarkerParams p = load_texture_marker_params("", {{"features", "akaze"}, {"min_inliers", "20"}});
  EXPECT_EQ(p.features, "akaze");
  EXPECT_EQ(p.min_inliers, 20);
  EXPECT_THROW(load_texture_marker_params("", {{"features", "surf"}}), std::runtime_error);
  EXPECT_THROW(load_texture_marker_params("", {{"min_inliers", "many"}}), std::runtime_error);
  EXPECT_THROW(load_texture_marker_params("", {{"colour", "red"}}), std::runtime_error);
  EXPECT_THROW(make_detector("texture", "", {{"reference", "/nonexistent/Marker3.ppm"}}), std::runtime_error);
}

/// The real sequences: every trusted frame found, the point errors within the bounds
/// (median 0.5 px, max 1.5 px), and no detection on other markers' frames with Marker3 as
/// the reference.
TEST(TextureMarker, RealFramesMatchTheGroundTruth)
{
  VSERVO_REQUIRE_SHARED("markers/Marker3.ppm");
  TextureMarkerParams params;
  params.reference = (test::shared_data_dir() / "markers" / "Marker3.ppm").string();
  TextureMarkerDetector detector(read_texture_reference(params.reference), params);
  for (const std::string sequence : {"marker_corny", "marker_corny_hard"}) {
    std::vector<double> errors;
    std::size_t trusted = 0;
    for (const GroundTruthFrame &gt : test::real_ground_truth(sequence)) {
      if (!gt.trusted)
        continue;
      ++trusted;
      const MarkerDetection d = detector.detect(test::read_real_frame(sequence, gt.frame));
      ASSERT_TRUE(d.found) << gt.frame;
      for (int k = 0; k < 4; ++k)
        errors.push_back(std::hypot(d.points[k].get_u() - gt.geometry->points[k].x,
                                    d.points[k].get_v() - gt.geometry->points[k].y));
      errors.push_back(std::hypot(d.center.get_u() - gt.geometry->center.x, d.center.get_v() - gt.geometry->center.y));
    }
    ASSERT_EQ(trusted, test::real_sequence_counts(sequence).trusted) << sequence;
    ASSERT_EQ(errors.size(), 5 * trusted) << sequence;
    std::sort(errors.begin(), errors.end());
    EXPECT_LE(errors[errors.size() / 2], 0.5) << sequence;
    EXPECT_LE(errors.back(), 1.5) << sequence;
  }
  const std::vector<std::pair<std::string, std::string>> others = {
      {"marker_color", "marker_color_01.png"},
      {"marker_thinline_hard", "marker_thinline_hard_25.png"},
      {"marker_thickline", "marker_thickline_15.png"}};
  for (const auto &[sequence, frame] : others) {
    test::ground_truth_row(test::real_ground_truth(sequence), sequence, frame);  // the frame is one of the sequence's
    EXPECT_FALSE(detector.detect(test::read_real_frame(sequence, frame)).found) << frame;
  }
}

}  // namespace
}  // namespace vservo
