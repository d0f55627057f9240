// The textured-picture detector against exact truth: the reference warped through a known
// homography onto a textured background (tilts to 60 degrees, scales 0.3 to 3), frames
// without the marker, tracking from a neighbouring view, and the real frames' ground truth.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "SharedData.h"
#include "features/DetectorFactory.h"
#include "features/TextureMarkerDetector.h"
#include "sim/GroundTruth.h"

namespace vservo {
namespace {

constexpr int kReferenceSide = 250;  // the course artwork's size

/// The project's default texture (Klimt) at the course artwork's 250 x 250 pixels.
cv::Mat klimt_reference()
{
  cv::Mat klimt = read_texture_reference(default_texture_reference()), reference;
  cv::resize(klimt, reference, cv::Size(kReferenceSide, kReferenceSide), 0, 0, cv::INTER_AREA);
  return reference;
}

/// Smooth random blobs and a light gradient: texture for keypoints, nothing like the picture.
cv::Mat background(const cv::Size &size, int seed)
{
  cv::Mat noise(size / 8, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(seed));
  rng.fill(noise, cv::RNG::UNIFORM, 40, 220);
  cv::Mat out;
  cv::resize(noise, out, size, 0, 0, cv::INTER_CUBIC);
  cv::GaussianBlur(out, out, cv::Size(0, 0), 2.0);
  return out;
}

/// A plate of kReferenceSide pixels seen by the project's camera (f = 823 px, principal
/// point 512, 384) rotated by `tilt_deg` about the axis at `axis_deg` in the plate, at the
/// distance where a fronto-parallel plate appears `scale` times its pixel size, shifted by
/// (du, dv) pixels.
cv::Matx33d view(double scale, double tilt_deg, double axis_deg, double du = 0, double dv = 0)
{
  const double f = 823.0, tilt = tilt_deg * CV_PI / 180.0, axis = axis_deg * CV_PI / 180.0;
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << std::cos(axis) * tilt, std::sin(axis) * tilt, 0.2);
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  const double z = f / scale;
  const cv::Matx33d k(f, 0, 512 + du, 0, f, 384 + dv, 0, 0, 1);
  const cv::Matx33d plane(r(0, 0), r(0, 1), 0, r(1, 0), r(1, 1), 0, r(2, 0), r(2, 1), z);
  const double c = kReferenceSide / 2.0;
  const cv::Matx33d centred(1, 0, -c, 0, 1, -c, 0, 0, 1);
  cv::Matx33d h = k * plane * centred;
  return h * (1.0 / h(2, 2));
}

cv::Point2d through(const cv::Matx33d &h, const cv::Point2d &p)
{
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

/// p1..p4 then the centre, through `h`.
std::vector<cv::Point2d> truth_points(const cv::Matx33d &h)
{
  const double s = kReferenceSide;
  return {through(h, {0, 0}), through(h, {s, 0}), through(h, {s, s}), through(h, {0, s}), through(h, {s / 2, s / 2})};
}

bool inside(const std::vector<cv::Point2d> &points, const cv::Size &size, double margin)
{
  return std::all_of(points.begin(), points.end(), [&](const cv::Point2d &p) {
    return p.x >= margin && p.y >= margin && p.x <= size.width - 1 - margin && p.y <= size.height - 1 - margin;
  });
}

cv::Mat rendered(const cv::Mat &reference, const cv::Matx33d &h, int seed)
{
  cv::Mat frame = background(cv::Size(1024, 768), seed);
  cv::Mat mask(reference.size(), CV_8U, cv::Scalar(255)), warped, warped_mask;
  cv::warpPerspective(reference, warped, cv::Mat(h), frame.size(), cv::INTER_LINEAR);
  cv::warpPerspective(mask, warped_mask, cv::Mat(h), frame.size(), cv::INTER_NEAREST);
  warped.copyTo(frame, warped_mask);
  return frame;
}

double worst_error(const MarkerDetection &d, const std::vector<cv::Point2d> &truth)
{
  double worst = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
    worst = std::max(worst, std::hypot(d.points[k].get_u() - truth[k].x, d.points[k].get_v() - truth[k].y));
  return std::max(worst, std::hypot(d.center.get_u() - truth[4].x, d.center.get_v() - truth[4].y));
}

TEST(TextureMarker, RenderedViewsGiveThePointsThroughTheHomography)
{
  const cv::Mat reference = klimt_reference();
  TextureMarkerDetector detector(reference);
  int cases = 0, seed = 0;
  for (const double scale : {0.3, 0.4, 0.5, 1.0, 2.0, 3.0}) {
    for (const double tilt : {0.0, 30.0, 45.0, 60.0}) {
      for (const double axis : {0.0, 90.0}) {
        const cv::Matx33d h = view(scale, tilt, axis);
        const std::vector<cv::Point2d> truth = truth_points(h);
        if (!inside(truth, cv::Size(1024, 768), 2.0))
          continue;  // the largest views leave the frame at some tilts
        ++cases;
        const MarkerDetection d = detector.detect(rendered(reference, h, ++seed));
        SCOPED_TRACE("scale " + std::to_string(scale) + " tilt " + std::to_string(tilt) + " axis " +
                     std::to_string(axis));
        // Where it must be found (measured envelope, see the README): tilts to 45 degrees from
        // scale 0.5 up, to 30 degrees at 0.4. ORB is not affine-invariant, so 60 degree tilts
        // and the 75-pixel plates of scale 0.3 are found only sometimes. Not finding is a
        // valid answer there; a wrong one is not.
        if ((scale >= 0.5 && tilt <= 45.0) || (scale >= 0.4 && tilt <= 30.0)) {
          EXPECT_TRUE(d.found);
        }
        if (!d.found)
          continue;
        ASSERT_EQ(d.points.size(), 4u);
        // Sub-pixel: the corners are extrapolated beyond the texture, so the bound is
        // looser for the smaller views.
        EXPECT_LT(worst_error(d, truth), scale < 0.5 ? 1.0 : 0.35) << "error " << worst_error(d, truth);
        ASSERT_TRUE(d.artwork_to_image);
      }
    }
  }
  EXPECT_GE(cases, 36);
}

TEST(TextureMarker, FramesWithoutTheMarkerAreNotFound)
{
  TextureMarkerDetector detector(klimt_reference());
  for (int seed = 100; seed < 104; ++seed)
    EXPECT_FALSE(detector.detect(background(cv::Size(1024, 768), seed)).found) << "background " << seed;
  // Another textured picture in the frame: keypoints galore, none of them the marker's.
  const cv::Mat other = cv::imread(
      "/usr/share/visp-images-data/ViSP-images/Solvay/Solvay_conference_1927_Version2_640x440.png", cv::IMREAD_COLOR);
  if (!other.empty()) {
    cv::Mat resized;
    cv::resize(other, resized, cv::Size(kReferenceSide, kReferenceSide));
    EXPECT_FALSE(detector.detect(rendered(resized, view(1.2, 20, 0), 7)).found);
  }
  EXPECT_FALSE(detector.detect(cv::Mat(768, 1024, CV_8UC3, cv::Scalar(128, 128, 128))).found);
}

TEST(TextureMarker, TrackingFollowsAMoveAndAgreesWithFullDetection)
{
  const cv::Mat reference = klimt_reference();
  TextureMarkerDetector detector(reference);
  const MarkerDetection first = detector.detect(rendered(reference, view(1.0, 30, 0), 1));
  ASSERT_TRUE(first.found);
  // The marker moves by about 20 pixels and turns a little: tracking must follow.
  const cv::Matx33d moved = view(1.05, 33, 10, 15, -12);
  const cv::Mat frame = rendered(reference, moved, 2);
  const MarkerDetection tracked = detector.track(frame, first);
  const MarkerDetection detected = detector.detect(frame);
  ASSERT_TRUE(tracked.found);
  ASSERT_TRUE(detected.found);
  EXPECT_LT(worst_error(tracked, truth_points(moved)), 0.35);
  for (int k = 0; k < 4; ++k)
    EXPECT_LT(std::hypot(tracked.points[k].get_u() - detected.points[k].get_u(),
                         tracked.points[k].get_v() - detected.points[k].get_v()),
              0.1);
  // A previous answer far from the marker: tracking falls back to full detection.
  MarkerDetection far = first;
  const cv::Matx33d shift(1, 0, -300, 0, 1, 200, 0, 0, 1);
  far.artwork_to_image = shift * *first.artwork_to_image;
  EXPECT_TRUE(detector.track(frame, far).found);
}

TEST(TextureMarker, ParametersFromYamlAndOverrides)
{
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
  VSERVO_REQUIRE_SHARED("real/marker_corny_hard");
  const auto data = test::shared_data_dir();
  TextureMarkerParams params;
  params.reference = (data / "markers" / "Marker3.ppm").string();
  TextureMarkerDetector detector(read_texture_reference(params.reference), params);
  for (const std::string sequence : {"marker_corny", "marker_corny_hard"}) {
    const std::vector<GroundTruthFrame> truth = load_ground_truth(data / "real" / "ground_truth" / (sequence + ".csv"));
    std::vector<double> errors;
    for (const GroundTruthFrame &gt : truth) {
      if (!gt.trusted)
        continue;
      const MarkerDetection d = detector.detect(cv::imread((data / "real" / sequence / gt.frame).string()));
      ASSERT_TRUE(d.found) << gt.frame;
      for (int k = 0; k < 4; ++k)
        errors.push_back(std::hypot(d.points[k].get_u() - gt.geometry->points[k].x,
                                    d.points[k].get_v() - gt.geometry->points[k].y));
      errors.push_back(std::hypot(d.center.get_u() - gt.geometry->center.x, d.center.get_v() - gt.geometry->center.y));
    }
    ASSERT_FALSE(errors.empty()) << sequence;
    std::sort(errors.begin(), errors.end());
    EXPECT_LE(errors[errors.size() / 2], 0.5) << sequence;
    EXPECT_LE(errors.back(), 1.5) << sequence;
  }
  for (const std::string other : {"marker_color/marker_color_01.png", "marker_thinline_hard/marker_thinline_hard_25.png",
                                  "marker_thickline/marker_thickline_15.png"}) {
    const cv::Mat frame = cv::imread((data / "real" / other).string());
    if (!frame.empty()) {
      EXPECT_FALSE(detector.detect(frame).found) << other;
    }
  }
}

}  // namespace
}  // namespace vservo
