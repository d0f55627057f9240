// Evaluation arithmetic on a tiny hand-made pair of detections and ground truth, the detections
// CSV reader, and the vservo eval command end to end.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/io/GroundTruth.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;

// Ground truth: four frames. a: trusted, points on a 100 px square; b: trusted; c: visible but
// not trusted; d: visible=0 (geometry present, marker partly outside).
std::string ground_truth_text()
{
  const std::string geometry = "1,0,0,0,1,0,0,0,1,150,150,100,100,200,100,200,200,100,200";
  return std::string(kGroundTruthHeader) + "\n" + "a.png,1,1,0.99," + geometry + "\n" + "b.png,1,1,0.99," +
         geometry + "\n" + "c.png,1,0,0.90," + geometry + "\n" + "d.png,0,0,0.80," + geometry + "\n" +
         "e.png,1,1,0.99," + geometry + "\n";
}

// Detections: a off by (0.3, 0.4) = 0.5 px on every point; b: p3 off by 6 px (fails 5 px);
// c found; d found (visible=0: reported apart); e unreadable; x not in the ground truth.
std::string detections_text()
{
  return std::string(kDetectionHeader) + "\n" +
         "a.png,1,1.0,150.3,150.4,100.3,100.4,200.3,100.4,200.3,200.4,100.3,200.4\n"
         "b.png,1,3.0,150,150,100,100,200,100,206,200,100,200\n"
         "c.png,1,2.0,150,150,100,100,200,100,200,200,100,200\n"
         "d.png,1,2.0,150,150,100,100,200,100,200,200,100,200\n"
         "e.png,unreadable,,,,,,,,,,,\n"
         "x.png,0,4.0,,,,,,,,,,\n";
}

TEST(Evaluation, HandMadePairGivesTheHandComputedFigures)
{
  const test::ScratchDirectory dir;
  const auto truth = load_ground_truth(test::write_file(dir / "vservo_eval_gt.csv", ground_truth_text()));
  const auto detections = load_detections(test::write_file(dir / "vservo_eval_det.csv", detections_text()));
  const EvaluationSummary s = evaluate(detections, truth, 5.0).summary;
  EXPECT_EQ(s.frames, 5u);
  EXPECT_EQ(s.only_in_detections, 1u);
  EXPECT_EQ(s.only_in_ground_truth, 0u);
  EXPECT_EQ(s.visible, 4u);
  EXPECT_EQ(s.trusted, 3u);
  EXPECT_EQ(s.trusted_found, 2u);
  EXPECT_EQ(s.successes, 1u);
  EXPECT_NEAR(s.success_rate(), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(s.invisible_found, 1u);
  EXPECT_EQ(s.invisible_not_found, 0u);
  EXPECT_EQ(s.unreadable, 1u);
  // Points of trusted found frames: a: 0.5 x4; b: 0, 0, 6, 0. Sorted: 0 0 0 .5 .5 .5 .5 6;
  // the median lies between the 4th and 5th (both 0.5).
  EXPECT_EQ(s.point_error.count, 8u);
  EXPECT_NEAR(s.point_error.median, 0.5, 1e-9);
  EXPECT_NEAR(s.point_error.p95, 0.5 + 0.65 * 5.5, 1e-9);  // position 6.65 between 0.5 and 6
  EXPECT_NEAR(s.point_error.max, 6.0, 1e-9);
  // Runtime over the 4 readable frames in both: 1, 3, 2, 2.
  EXPECT_EQ(s.runtime.count, 4u);
  EXPECT_NEAR(s.runtime.mean, 2.0, 1e-12);
  EXPECT_NEAR(s.runtime.std, std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(s.runtime.median, 2.0, 1e-12);
}

TEST(Evaluation, ToleranceDecidesSuccess)
{
  const test::ScratchDirectory dir;
  const auto truth = load_ground_truth(test::write_file(dir / "vservo_eval_gt.csv", ground_truth_text()));
  const auto detections = load_detections(test::write_file(dir / "vservo_eval_det.csv", detections_text()));
  EXPECT_EQ(evaluate(detections, truth, 6.5).summary.successes, 2u);
  EXPECT_EQ(evaluate(detections, truth, 0.4).summary.successes, 0u);
}

TEST(DetectionCsv, WrittenRowsReadBack)
{
  DetectionRecord found{"f.png", DetectionStatus::found, 0.25, {1.5, 2.5}, {}};
  for (int k = 0; k < 4; ++k)
    found.points[k] = cv::Point2d(10.0 * k, 20.0 * k + 0.125);
  const DetectionRecord missing{"g.png", DetectionStatus::not_found, 0.5, {}, {}};
  const DetectionRecord unreadable{"h.png", DetectionStatus::unreadable, std::nullopt, {}, {}};
  std::ostringstream out;
  out << kDetectionHeader << '\n';
  for (const auto &r : {found, missing, unreadable})
    write_detection_row(out, r);
  EXPECT_NE(out.str().find("g.png,0,0.5000,,,,,,,,,,\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("h.png,unreadable,,,,,,,,,,,\n"), std::string::npos) << out.str();
  const test::ScratchDirectory dir;
  const auto back = load_detections(test::write_file(dir / "rt.csv", out.str()));
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].status, DetectionStatus::found);
  EXPECT_DOUBLE_EQ(back[0].points[3].y, 60.125);
  EXPECT_EQ(back[1].status, DetectionStatus::not_found);
  EXPECT_EQ(back[2].status, DetectionStatus::unreadable);
  EXPECT_FALSE(back[2].ms);
}

TEST(DetectionCsv, ErrorsNameFileAndLine)
{
  const test::ScratchDirectory dir;
  const fs::path path = dir / "bad.csv";
  const std::string header = std::string(kDetectionHeader) + "\n";
  const std::pair<std::string, std::string> cases[] = {
      {header + "a.png,yes,1,,,,,,,,,,\n", ":2: column 'found' must be 1, 0 or unreadable"},
      {header + "a.png,1,1,1,2,3\n", ":2: expected 13"},
      {header + "a.png,0,1,5,,,,,,,,,\n", ":2: column 'cx' must be empty"},
      {header + "a.png,1,1,1,2,3,4,5,6,7,8,x,11\n", ":2: column 'p4x': expected a decimal number"},
      {"frame,found\n", ":1: expected the header"},
  };
  for (const auto &[text, expected] : cases) {
    test::write_file(path, text);
    try {
      load_detections(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find(path.string() + expected), std::string::npos) << e.what();
    }
  }
}

TEST(EvalCommand, WritesSummaryPerFrameCsvAndPlots)
{
  const test::ScratchDirectory dir;
  const fs::path gt = test::write_file(dir / "gt.csv", ground_truth_text());
  const fs::path det = test::write_file(dir / "det.csv", detections_text());
  const std::string command = std::string(VSERVO_VSERVO_BINARY) + " eval --detections " + det.string() + " --gt " +
                              gt.string() + " --out " + (dir / "out").string() + " > " + (dir / "stdout.txt").string() +
                              " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string text = test::read_file(dir / "stdout.txt");
  EXPECT_NE(text.find("1 / 3 trusted"), std::string::npos) << text;
  EXPECT_NE(text.find("median 0.500  p95 4.075  max 6.000"), std::string::npos) << text;
  EXPECT_TRUE(fs::exists(dir / "out/summary.txt"));
  std::ifstream summary_csv(dir / "out/summary.csv");
  std::string summary_header, summary_row;
  std::getline(summary_csv, summary_header);
  std::getline(summary_csv, summary_row);
  EXPECT_EQ(summary_header, "frames,visible,trusted,success,success_rate,trusted_found,visible0_found,"
                            "visible0_not_found,unreadable,median_err_px,p95_err_px,max_err_px,mean_ms,std_ms,median_ms");
  // 5 frames in both (a-e), 4 visible, 3 trusted (a, b, e), 1 success (a), 2 trusted found,
  // d found with visible=0, e unreadable; times of a-d: 1, 3, 2, 2 ms.
  EXPECT_EQ(summary_row, "5,4,3,1,0.3333,2,1,0,1,0.5000,4.0750,6.0000,2.0000,0.8165,2.0000");
  std::ifstream per_frame(dir / "out/per_frame.csv");
  std::string header, first;
  std::getline(per_frame, header);
  std::getline(per_frame, first);
  EXPECT_EQ(header, "frame,visible,trusted,found,e1,e2,e3,e4,max_error,success,ms");
  EXPECT_EQ(first, "a.png,1,1,1,0.5000,0.5000,0.5000,0.5000,0.5000,1,1.0000");
  EXPECT_TRUE(fs::exists(dir / "out/errors.png"));
  EXPECT_TRUE(fs::exists(dir / "out/runtime.png"));
}

}  // namespace
}  // namespace vservo
