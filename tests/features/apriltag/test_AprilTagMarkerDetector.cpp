// SPDX-License-Identifier: GPL-2.0-or-later
// The AprilTag detector against ViSP's own benchmark (visp-images-data AprilTag/benchmark:
// corners and poses given there, every family) and against a tag warped through a known
// homography (the pixel convention and the corner order).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpPoseVector.h>

#include "support/ShippedConfig.h"
#include <vservo/features/apriltag/AprilTagMarkerDetector.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {
namespace {

const std::filesystem::path kBenchmark = "/usr/share/visp-images-data/ViSP-images/AprilTag/benchmark";

/// visp-images-data is a required dependency (make deps installs it): without it the checks
/// against ViSP's benchmark fail rather than skip.
::testing::AssertionResult benchmark_installed()
{
  if (std::filesystem::is_directory(kBenchmark))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "visp-images-data (a required dependency, make deps) is not installed: "
                                       << kBenchmark;
}

struct BenchmarkFamily {
  const char *file;    ///< name in the benchmark's files
  const char *family;  ///< our family name
  double size_scale;   ///< black square / whole tag (the benchmark's 0.25 m is the whole tag)
};

// The benchmark's families with the ratio ViSP's own test (testAprilTag.cpp) applies.
const BenchmarkFamily kFamilies[] = {
    {"tag16_05", "16h5", 6.0 / 8},          {"tag21_07", "circle21h7", 5.0 / 9},
    {"tag25_09", "25h9", 7.0 / 9},          {"tag36_11", "36h11", 8.0 / 10},
    {"tag41_12", "standard41h12", 5.0 / 9}, {"tag48_12", "custom48h12", 6.0 / 10},
    {"tag49_12", "circle49h12", 5.0 / 11},  {"tag52_13", "standard52h13", 6.0 / 10},
};

/// corners_<family>.txt: per tag a line with the id, then four lines "x y".
std::map<int, std::vector<cv::Point2d>> read_corners(const std::filesystem::path &path)
{
  std::ifstream in(path);
  std::map<int, std::vector<cv::Point2d>> corners;
  int id = 0;
  double x[8];
  while (in >> id >> x[0] >> x[1] >> x[2] >> x[3] >> x[4] >> x[5] >> x[6] >> x[7])
    for (int k = 0; k < 4; ++k)
      corners[id].emplace_back(x[2 * k], x[2 * k + 1]);
  return corners;
}

vpHomogeneousMatrix read_pose(const std::filesystem::path &path)
{
  std::ifstream in(path);
  vpHomogeneousMatrix m;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c)
      in >> m[r][c];
  return m;
}

AprilTagParams benchmark_params(const BenchmarkFamily &f, int id)
{
  AprilTagParams p;
  p.family = f.family;
  p.tag_id = id;
  // Tags 0..2 are 0.25 m, tags 3 and 4 half that.
  p.tag_size = (id < 3 ? 0.25 : 0.125) * f.size_scale;
  return p;
}

// The camera of ViSP's test; it gives the principal point in the library's convention (pixel
// centres at +0.5), the detections are in the project's.
vpCameraParameters benchmark_camera() { return vpCameraParameters(700.0, 700.0, 320.0 - 0.5, 240.0 - 0.5); }

TEST(AprilTag, BenchmarkCornersWithinHalfAPixelForEveryFamily)
{
  ASSERT_TRUE(benchmark_installed());
  for (const BenchmarkFamily &f : kFamilies) {
    SCOPED_TRACE(f.family);
    const cv::Mat image = cv::imread((kBenchmark / "640x480" / (std::string(f.file) + "_640x480.png")).string(),
                                     cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(image.empty());
    const auto truth = read_corners(kBenchmark / "640x480" / ("corners_" + std::string(f.file) + ".txt"));
    ASSERT_EQ(truth.size(), 5u);
    // One detector per family (building a big family's decoder takes a while): every tag via
    // decode(), and the marker interface for tag 2.
    AprilTagMarkerDetector detector(benchmark_params(f, 2));
    const std::vector<DecodedTag> tags = detector.decode(image);
    EXPECT_EQ(tags.size(), 5u);
    for (const auto &[id, corners] : truth) {
      const auto tag = std::find_if(tags.begin(), tags.end(), [id = id](const DecodedTag &t) { return t.id == id; });
      ASSERT_NE(tag, tags.end()) << "tag " << id;
      for (int k = 0; k < 4; ++k)
        EXPECT_LE(std::hypot(tag->corners[k].x - corners[k].x, tag->corners[k].y - corners[k].y), 0.5)
            << "tag " << id << " corner " << k + 1;
    }
    const MarkerDetection d = detector.detect(image);
    ASSERT_TRUE(d.found);
    ASSERT_EQ(d.points.size(), 4u);
    cv::Point2d mean(0, 0);
    for (int k = 0; k < 4; ++k) {
      // The files use the library's convention; the marker's points the project's (-0.5).
      const cv::Point2d expected = truth.at(2)[k] - cv::Point2d(0.5, 0.5);
      EXPECT_LE(std::hypot(d.points[k].get_u() - expected.x, d.points[k].get_v() - expected.y), 0.5);
      mean += expected / 4.0;
    }
    // The centre lies near the corners' mean (perspective moves it a little).
    EXPECT_LT(std::hypot(d.center.get_u() - mean.x, d.center.get_v() - mean.y), 3.0);
  }
}

TEST(AprilTag, BenchmarkPoseOfTag0ForEveryFamily)
{
  ASSERT_TRUE(benchmark_installed());
  for (const BenchmarkFamily &f : kFamilies) {
    SCOPED_TRACE(f.family);
    const cv::Mat image = cv::imread((kBenchmark / "640x480" / (std::string(f.file) + "_640x480.png")).string(),
                                     cv::IMREAD_GRAYSCALE);
    AprilTagMarkerDetector detector(benchmark_params(f, 0));
    const std::optional<vpHomogeneousMatrix> pose = detector.pose(detector.detect(image), benchmark_camera());
    ASSERT_TRUE(pose);
    const vpHomogeneousMatrix truth = read_pose(kBenchmark / "640x480" / "cMo_0.txt");
    // ViSP's own test's bounds for tag 0: RMS over the three components of the translation
    // difference < 0.025 m and of the theta-u difference < 0.04 rad.
    const vpPoseVector p(*pose), t(truth);
    double translation = 0, rotation = 0;
    for (unsigned k = 0; k < 3; ++k) {
      translation += (p[k] - t[k]) * (p[k] - t[k]) / 3.0;
      rotation += (p[k + 3] - t[k + 3]) * (p[k + 3] - t[k + 3]) / 3.0;
    }
    EXPECT_LT(std::sqrt(translation), 0.025);
    EXPECT_LT(std::sqrt(rotation), 0.04);
  }
}

TEST(AprilTag, EveryFamilyFindsItsFiveTagsAt1920x1080)
{
  ASSERT_TRUE(benchmark_installed());
  for (const BenchmarkFamily &f : kFamilies) {
    const cv::Mat image = cv::imread((kBenchmark / "1920x1080" / (std::string(f.file) + "_1920x1080.png")).string(),
                                     cv::IMREAD_GRAYSCALE);
    AprilTagMarkerDetector detector(benchmark_params(f, 0));
    std::vector<int> ids;
    for (const DecodedTag &tag : detector.decode(image))
      ids.push_back(tag.id);
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 3, 4})) << f.family;
  }
}

TEST(AprilTag, WarpedTagGivesTheCornersThroughTheHomographyInTheDocumentedOrder)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::apriltag);  // 36h11 id 0
  cv::Mat bgr, grey;
  vpImageConvert::convert(artwork.image, bgr);
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  // Upright, scaled 1.6x, slightly tilted: p1 must be the bottom-left corner, then
  // counter-clockwise in the image.
  const cv::Matx33d h(1.6, 0.05, 300.0, -0.03, 1.5, 150.0, 1e-5, 6e-5, 1.0);
  cv::Mat frame;
  cv::warpPerspective(grey, frame, cv::Mat(h), cv::Size(1024, 768), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(255));
  AprilTagMarkerDetector detector;
  const MarkerDetection d = detector.detect(frame);
  ASSERT_TRUE(d.found);
  // Artwork corners of the black square: bottom-left, bottom-right, top-right, top-left.
  const cv::Point2d expected[4] = {{24.5, 224.5}, {224.5, 224.5}, {224.5, 24.5}, {24.5, 24.5}};
  for (int k = 0; k < 4; ++k) {
    const cv::Vec3d q = h * cv::Vec3d(expected[k].x, expected[k].y, 1.0);
    EXPECT_NEAR(d.points[k].get_u(), q[0] / q[2], 0.1) << "p" << k + 1;
    EXPECT_NEAR(d.points[k].get_v(), q[1] / q[2], 0.1) << "p" << k + 1;
  }
  const cv::Vec3d c = h * cv::Vec3d(124.5, 124.5, 1.0);
  EXPECT_NEAR(d.center.get_u(), c[0] / c[2], 0.1);
  EXPECT_NEAR(d.center.get_v(), c[1] / c[2], 0.1);
}

TEST(AprilTag, OtherIdsAndEmptyFramesAreNotFound)
{
  ASSERT_TRUE(benchmark_installed());
  const cv::Mat image = cv::imread((kBenchmark / "640x480" / "tag36_11_640x480.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(image.empty()) << kBenchmark / "640x480" / "tag36_11_640x480.png";
  AprilTagParams p;
  p.tag_id = 7;  // the benchmark shows ids 0..4
  EXPECT_FALSE(AprilTagMarkerDetector(p).detect(image).found);
  EXPECT_FALSE(AprilTagMarkerDetector().detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128))).found);
}

TEST(AprilTag, FactoryAppliesCommandLineOverrides)
{
  const auto detector = make_detector("apriltag", "", {{"family", "25h9"}, {"tag_id", "3"}, {"decimation", "2"}});
  const auto &tag = dynamic_cast<const AprilTagMarkerDetector &>(*detector);
  EXPECT_EQ(tag.params().family, "25h9");
  EXPECT_EQ(tag.params().tag_id, 3);
  EXPECT_DOUBLE_EQ(tag.params().decimation, 2.0);
  EXPECT_THROW(make_detector("apriltag", "", {{"family", "99h1"}}), std::runtime_error);
  EXPECT_THROW(make_detector("apriltag", "", {{"reference", "x.png"}}), std::runtime_error);
}

TEST(AprilTag, ShippedConfigHoldsEveryParameterAtItsDefault)
{
  test::expect_every_parameter_in_shipped_config("apriltag", "apriltag/AprilTagParams");
  EXPECT_TRUE(load_apriltag_params(std::string(VSERVO_SOURCE_DIR) + "/data/config/apriltag.yml") == AprilTagParams{});
}

// Tracking mode searches around the last answer with the quads found on a decimated image; the
// corners, refined at full resolution, are where the full-frame search puts them. An answer far
// from the tag leaves it to the full frame, which still finds it.
TEST(AprilTag, TrackingFindsTheCornersTheFullFrameFinds)
{
  SceneRenderer renderer(course_camera(), make_marker_artwork(MarkerKind::apriltag).image, draw_default_background());
  const auto view = [&](double roll, double shift) {
    const vpHomogeneousMatrix camera_T_plate =
        vpHomogeneousMatrix(vpTranslationVector(shift, 0, 0.5), vpThetaUVector(0, 0, roll)) *
        vpHomogeneousMatrix(vpTranslationVector(0, 0, 0), vpThetaUVector(M_PI, 0, 0));
    return renderer.render_bgr(camera_T_plate.inverse(), vpHomogeneousMatrix());
  };
  AprilTagMarkerDetector detector;
  const MarkerDetection previous = detector.detect(view(0.12, 0.0));
  ASSERT_TRUE(previous.found);
  const cv::Mat next = view(0.15, 0.01);
  const MarkerDetection full = detector.detect(next);
  const MarkerDetection tracked = detector.track(next, previous);
  ASSERT_TRUE(full.found && tracked.found);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_LT(vpImagePoint::distance(full.points[k], tracked.points[k]), 0.05) << "p" << k + 1;
  MarkerDetection elsewhere = previous;
  for (vpImagePoint &p : elsewhere.points)
    p = vpImagePoint(20 + p.get_i() / 20, 20 + p.get_j() / 20);  // a small tag in the top-left corner
  const MarkerDetection recovered = detector.track(next, elsewhere);
  ASSERT_TRUE(recovered.found);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_LT(vpImagePoint::distance(full.points[k], recovered.points[k]), 1e-9) << "p" << k + 1;
}

}  // namespace
}  // namespace vservo
