// SPDX-License-Identifier: GPL-2.0-or-later
// Evaluation arithmetic on a tiny hand-made pair of detections and ground truth.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "support/HandMadeEvaluation.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/io/GroundTruth.h>

namespace vservo {
namespace {

using test::detections_text;
using test::ground_truth_text;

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

}  // namespace
}  // namespace vservo
