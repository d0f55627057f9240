// Synthetic sequences: the renderer places the marker where the ground truth says, the
// ground truth is the exact projection and loads with the real sequences' loader, the
// degradations keep the geometry, specs are checked, and everything is deterministic.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "CommandRunner.h"
#include "ScratchDir.h"
#include "SharedData.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/PlateGeometry.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/synth/SequencePlan.h>
#include <vservo/synth/SequenceSpec.h>
#include <vservo/synth/SyntheticDegradations.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::run_vservo;

std::string file_bytes(const fs::path &path)
{
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path write_spec(const fs::path &dir, const std::string &name, const std::string &body)
{
  const fs::path path = dir / (name + ".yml");
  std::ofstream(path) << "%YAML:1.0\n" << body;
  return path;
}

// Coverage-weighted centroid of one disc colour of the colour marker near `seed` (plate pure
// green, discs pure red/blue: an edge pixel's disc channel is the disc's coverage).
cv::Point2d disc_centroid(const cv::Mat &bgr, bool red, const cv::Point2d &seed, int radius)
{
  cv::Point2d sum(0, 0);
  double total = 0;
  for (int y = std::max(0, int(seed.y) - radius); y < std::min(bgr.rows, int(seed.y) + radius); ++y)
    for (int x = std::max(0, int(seed.x) - radius); x < std::min(bgr.cols, int(seed.x) + radius); ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      const int disc = red ? p[2] : p[0], other = red ? p[0] : p[2];
      if (other > 20 || std::abs(disc + p[1] - 255) > 20)
        continue;
      sum += (disc / 255.0) * cv::Point2d(x, y);
      total += disc / 255.0;
    }
  return total > 0 ? sum / total : cv::Point2d(-1e9, -1e9);
}

TEST(SyntheticView, GroundTruthIsTheExactProjectionOfTheReferencePoints)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::thickline);
  const Plate plate{cv::Size(250, 250), kMarkerPlateSizeM, kMarkerPlateSizeM};
  MarkerView view;
  view.centre_px = {430, 300};
  view.distance_m = 0.8;
  view.roll_deg = 130;
  view.tilt_x_deg = 50;
  view.tilt_y_deg = -35;
  const vpHomogeneousMatrix cMp = camera_T_marker(view, course_camera().parameters);
  const GroundTruthFrame truth = exact_ground_truth("f.png", artwork, course_camera(), cMp);
  ASSERT_TRUE(truth.geometry);
  EXPECT_TRUE(truth.visible);
  EXPECT_TRUE(truth.trusted);
  for (int k = 0; k < 4; ++k) {
    // Independent of H: the 3-D point transformed and projected by the pinhole model.
    cv::Point2d projected;
    ASSERT_TRUE(project_plate_point(course_camera().parameters, cMp, plate_point(plate, artwork.reference_points[k]), projected));
    EXPECT_LT(cv::norm(projected - truth.geometry->points[k]), 1e-9) << "p" << k + 1;
  }
  // The view's centre is where the plate's centre projects.
  cv::Point2d centre;
  ASSERT_TRUE(project_plate_point(course_camera().parameters, cMp, plate_point(plate, {124.5, 124.5}), centre));
  EXPECT_LT(cv::norm(centre - view.centre_px), 1e-9);
}

TEST(SyntheticView, ClockwiseRollAndUprightNominalView)
{
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::color);
  MarkerView view;
  GroundTruthFrame t = exact_ground_truth("f", artwork, course_camera(), camera_T_marker(view, course_camera().parameters));
  // Upright: red (p1) top-left, p2 to its right, p4 below it; 0.25 m at 0.5 m = 411.5 px.
  EXPECT_LT(t.geometry->points[0].x, t.geometry->points[1].x);
  EXPECT_LT(t.geometry->points[0].y, t.geometry->points[3].y);
  const double p1_to_p2_mm = artwork.reference_points[1].x - artwork.reference_points[0].x;  // 1 mm per artwork px
  EXPECT_NEAR(t.geometry->points[1].x - t.geometry->points[0].x, p1_to_p2_mm * 0.001 * 823 / 0.5, 1e-6);
  view.roll_deg = 90;  // clockwise in the image: p1 goes to the top-right
  t = exact_ground_truth("f", artwork, course_camera(), camera_T_marker(view, course_camera().parameters));
  EXPECT_GT(t.geometry->points[0].x, 512);
  EXPECT_LT(t.geometry->points[0].y, 384);
}

TEST(SyntheticScene, RenderedDiscsAreWhereTheGroundTruthSays)
{
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::color), draw_default_background());
  // Fronto-parallel views (any roll, position, distance): the projection is affine, so each
  // disc's area centroid is exactly its projected centre.
  for (const MarkerView &view : {MarkerView{{512, 384}, 0.5, 0, 0, 0}, MarkerView{{380, 470}, 0.7, 37, 0, 0},
                                 MarkerView{{650, 300}, 1.2, -110, 0, 0}}) {
    const SyntheticFrame frame = scene.render(view, {}, 0, "f.png");
    ASSERT_TRUE(frame.truth.visible);
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d truth = frame.truth.geometry->points[k];
      // A window 1.4 disc radii wide: the whole disc, nothing of its neighbours.
      const int window = static_cast<int>(1.4 * 0.035 * course_camera().parameters.get_px() / view.distance_m) + 3;
      const cv::Point2d rendered = disc_centroid(frame.image, k == 0, truth, window);
      EXPECT_LT(cv::norm(rendered - truth), 0.1) << "p" << k + 1 << " at distance " << view.distance_m;
    }
  }
}

TEST(SyntheticScene, PointOutsideTheImageMakesTheFrameInvisible)
{
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::texture), draw_default_background());
  MarkerView view;
  view.centre_px = {100, 384};  // the plate's left corners leave the image
  const GroundTruthFrame t = scene.ground_truth(view, "f");
  EXPECT_FALSE(t.visible);
  EXPECT_FALSE(t.trusted);
  EXPECT_TRUE(t.geometry);
  view.centre_px = {512, 384};
  EXPECT_TRUE(scene.ground_truth(view, "f").visible);
}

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

TEST(SequenceSpec, EveryCommittedSpecLoadsAndEachMarkerHasEasyAndHard)
{
  const fs::path dir = test::source_dir() / "data" / "sequences";
  for (const std::string &marker : marker_kind_names())
    for (const char *level : {"easy", "hard"}) {
      const fs::path path = dir / (marker + "_" + level + ".yml");
      ASSERT_TRUE(fs::exists(path)) << path;
      const SequenceSpec spec = load_sequence_spec(path);
      EXPECT_LE(spec.frames, 60) << path << ": keep sequences quick to render";
      if (std::string(level) == "hard") {
        EXPECT_GT(spec.occlusion_probability, 0.0) << path;
        EXPECT_GT(spec.out_of_view_probability, 0.0) << path;
        EXPECT_GT(spec.motion_blur_px.max, 0.0) << path;
        EXPECT_GT(spec.gradient.max, 0.0) << path;
        EXPECT_EQ(spec.background, "clutter") << path;
      }
    }
}

TEST(SequenceSpec, ErrorsNameTheFileAndTheKey)
{
  const fs::path dir = test::scratch_dir();
  const auto message = [&](const std::string &body) {
    try {
      load_sequence_spec(write_spec(dir, "bad", body));
    } catch (const std::runtime_error &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("frame: 3\n").find("unknown key 'frame'"), std::string::npos);
  EXPECT_NE(message("tilt_x_deg: [30, 10]\n").find("key 'tilt_x_deg'"), std::string::npos);
  EXPECT_NE(message("distance_m: [0.5, 0.6, 0.7]\n").find("two numbers"), std::string::npos);
  EXPECT_NE(message("frames: 0\n").find("key 'frames'"), std::string::npos);
  EXPECT_NE(message("jpeg_quality: [0, 50]\n").find("key 'jpeg_quality'"), std::string::npos);
  EXPECT_NE(message("gain: high\n").find("key 'gain'"), std::string::npos);
  EXPECT_NE(message("frames: 3\n").find("no error"), std::string::npos);
  try {
    load_sequence_spec(dir / "missing.yml");
    ADD_FAILURE() << "a missing spec must throw";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("missing.yml"), std::string::npos);
  }
}

TEST(SequencePlan, HardSpecHasOccludedAndOutOfViewFramesMarkedInvisible)
{
  const SequenceSpec spec = load_sequence_spec(test::source_dir() / "data" / "sequences" / "color_hard.yml");
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::color), draw_default_background());
  const std::vector<PlannedFrame> plan = plan_sequence(spec, scene, "color_hard");
  ASSERT_EQ(plan.size(), static_cast<std::size_t>(spec.frames));
  int occluded = 0, pushed = 0, invisible = 0;
  for (const PlannedFrame &f : plan) {
    occluded += f.occluded;
    pushed += f.out_of_view;
    invisible += !scene.ground_truth(f.view, f.name).visible;
    EXPECT_GE(f.view.distance_m, spec.distance_m.min);
    EXPECT_LE(f.view.distance_m, spec.distance_m.max);
  }
  EXPECT_GT(occluded, 0);
  EXPECT_GT(pushed, 0);
  EXPECT_GT(invisible, 0);
  EXPECT_EQ(plan.front().name, "color_hard_001.png");
}

TEST(SynthCommand, GroundTruthLoadsWithTheRealLoaderAndIsTheProjectArtworksH)
{
  const fs::path dir = test::scratch_dir();
  const auto r = run_vservo("synth --marker thinline --spec " +
                            (test::source_dir() / "data" / "sequences" / "thinline_hard.yml").string() +
                            " --frames 6 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<GroundTruthFrame> truth = load_ground_truth(dir / "ground_truth.csv");
  ASSERT_EQ(truth.size(), 6u);
  const MarkerArtwork artwork = make_marker_artwork(MarkerKind::thinline);
  for (const GroundTruthFrame &t : truth) {
    EXPECT_TRUE(fs::exists(dir / t.frame)) << t.frame;
    ASSERT_TRUE(t.geometry);
    EXPECT_EQ(t.trusted, t.visible);
    EXPECT_DOUBLE_EQ(t.geometry->artwork_to_image(2, 2), 1.0);
    // p1..p4 and c are H applied to the project's own artwork points (written to 1e-3 px).
    for (int k = 0; k < 4; ++k)
      EXPECT_LT(cv::norm(apply_homography(t.geometry->artwork_to_image, artwork.reference_points[k]) -
                         t.geometry->points[k]), 2e-3);
    EXPECT_LT(cv::norm(apply_homography(t.geometry->artwork_to_image, artwork.center) - t.geometry->center), 2e-3);
    const cv::Mat image = cv::imread((dir / t.frame).string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(image.cols, 1024);
    EXPECT_EQ(image.rows, 768);
  }
  EXPECT_TRUE(fs::exists(dir / "conditions.csv"));
}

TEST(SynthCommand, SameSpecAndSeedGiveIdenticalFramesAndGroundTruth)
{
  const fs::path dir = test::scratch_dir();
  const std::string body =
      "frames: 2\nseed: 5\nbackground: clutter\nroll_deg: [-90, 90]\ntilt_x_deg: [0, 40]\nnoise_sigma: [5, 8]\n"
      "motion_blur_px: [2, 6]\ngradient: [0.2, 0.4]\njpeg_quality: [50, 80]\nocclusion_probability: 1\n";
  const fs::path spec = write_spec(dir, "det", body);
  const fs::path other = write_spec(dir, "det_seed6", std::string(body).replace(body.find("seed: 5"), 7, "seed: 6"));
  for (const std::string run : {"a", "b"})
    ASSERT_EQ(run_vservo("synth --marker apriltag --spec " + spec.string() + " --out " + (dir / run).string()).exit_code, 0);
  ASSERT_EQ(run_vservo("synth --marker apriltag --spec " + other.string() + " --out " + (dir / "c").string()).exit_code, 0);
  EXPECT_EQ(file_bytes(dir / "a" / "ground_truth.csv"), file_bytes(dir / "b" / "ground_truth.csv"));
  for (const char *frame : {"det_001.png", "det_002.png"}) {
    ASSERT_FALSE(file_bytes(dir / "a" / frame).empty());
    EXPECT_EQ(file_bytes(dir / "a" / frame), file_bytes(dir / "b" / frame)) << frame;
  }
  // Another seed is another sequence.
  EXPECT_NE(file_bytes(dir / "a" / "det_002.png"), file_bytes(dir / "c" / "det_seed6_002.png"));
}

TEST(SynthCommand, ColourMarkerEasySequenceDetectsAndEvaluates)
{
  const fs::path dir = test::scratch_dir();
  const fs::path spec = test::source_dir() / "data" / "sequences" / "color_easy.yml";
  ASSERT_EQ(run_vservo("synth --marker color --spec " + spec.string() + " --frames 5 --out " + (dir / "frames").string())
                .exit_code,
            0);
  const auto detect = run_vservo("detect --marker color --out " + (dir / "det.csv").string() + " " +
                                 (dir / "frames").string());
  ASSERT_EQ(detect.exit_code, 0) << detect.output;
  const auto eval = run_vservo("eval --detections " + (dir / "det.csv").string() + " --gt " +
                               (dir / "frames" / "ground_truth.csv").string() + " --out " + (dir / "eval").string());
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  EXPECT_NE(eval.output.find("success:          5 / 5 trusted"), std::string::npos) << eval.output;
  const EvaluationSummary s =
      evaluate(load_detections(dir / "det.csv"), load_ground_truth(dir / "frames" / "ground_truth.csv"), 5.0).summary;
  EXPECT_EQ(s.successes, 5u);
  EXPECT_LT(s.point_error.max, 0.3);  // the renderer's discs and the exact truth agree closely
}

TEST(SynthCommand, RejectsBadInputWithOneLine)
{
  const fs::path dir = test::scratch_dir();
  const std::string out = " --out " + (dir / "out").string();
  const std::pair<std::string, std::string> cases[] = {
      {"synth --marker colour --spec x.yml" + out, "colour"},
      {"synth --marker color --spec /nonexistent/spec.yml" + out, "/nonexistent/spec.yml"},
  };
  for (const auto &[arguments, expected] : cases) {
    const test::CommandResult r = run_vservo(arguments);
    EXPECT_NE(r.exit_code, 0) << arguments;
    EXPECT_NE(r.output.find(expected), std::string::npos) << arguments << " printed: " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << arguments << " printed: " << r.output;
    if (expected == "/nonexistent/spec.yml") {
      EXPECT_EQ(r.exit_code, 1) << "a failure while running, not a bad command line";
    }
  }
}

}  // namespace
}  // namespace vservo
