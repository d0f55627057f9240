// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo synth` end to end: its ground truth loads with the real sequences' loader and is the
// project artwork's homography, the same spec and seed give the same files, the colour marker's
// easy sequence detects and evaluates, and bad input is refused in one line.

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/SharedData.h"
#include "support/TestFiles.h"
#include <vservo/camera/CameraModel.h>
#include <vservo/core/Homography.h>
#include <vservo/eval/DetectionCsv.h>
#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/PlateGeometry.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::run_vservo;

TEST(SynthCommand, GroundTruthLoadsWithTheRealLoaderAndIsTheProjectArtworksH)
{
  const test::ScratchDirectory dir;
  const auto r = run_vservo("synth --marker thinline --spec " +
                            (test::source_dir() / "data" / "sequences" / "thinline_hard.yml").string() +
                            " --frames 6 --out " + dir.path().string());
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
  const test::ScratchDirectory dir;
  const std::string body =
      "frames: 2\nseed: 5\nbackground: clutter\nroll_deg: [-90, 90]\ntilt_x_deg: [0, 40]\nnoise_sigma: [5, 8]\n"
      "motion_blur_px: [2, 6]\ngradient: [0.2, 0.4]\njpeg_quality: [50, 80]\nocclusion_probability: 1\n";
  const fs::path spec = test::write_file(dir / "det.yml", "%YAML:1.0\n" + body);
  const std::string seed6 = std::string(body).replace(body.find("seed: 5"), 7, "seed: 6");
  const fs::path other = test::write_file(dir / "det_seed6.yml", "%YAML:1.0\n" + seed6);
  for (const std::string run : {"a", "b"})
    ASSERT_EQ(run_vservo("synth --marker apriltag --spec " + spec.string() + " --out " + (dir / run).string()).exit_code, 0);
  ASSERT_EQ(run_vservo("synth --marker apriltag --spec " + other.string() + " --out " + (dir / "c").string()).exit_code, 0);
  EXPECT_EQ(test::read_file(dir / "a" / "ground_truth.csv"), test::read_file(dir / "b" / "ground_truth.csv"));
  for (const char *frame : {"det_001.png", "det_002.png"}) {
    ASSERT_FALSE(test::read_file(dir / "a" / frame).empty());
    EXPECT_EQ(test::read_file(dir / "a" / frame), test::read_file(dir / "b" / frame)) << frame;
  }
  // Another seed is another sequence.
  EXPECT_NE(test::read_file(dir / "a" / "det_002.png"), test::read_file(dir / "c" / "det_seed6_002.png"));
}

TEST(SynthCommand, ColourMarkerEasySequenceDetectsAndEvaluates)
{
  const test::ScratchDirectory dir;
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
  const test::ScratchDirectory dir;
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
