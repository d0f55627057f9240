// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo eval` end to end on the hand-made pair: the summary it prints, its CSV files and plots.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/HandMadeEvaluation.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::detections_text;
using test::ground_truth_text;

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
                            "visible0_not_found,unreadable,median_err_px,p95_err_px,max_err_px,mean_ms,std_ms,median_ms,"
                            "visible0_within_tolerance");
  // 5 frames in both (a-e), 4 visible, 3 trusted (a, b, e), 1 success (a), 2 trusted found,
  // d found with visible=0 (at its ground truth: within the tolerance), e unreadable; times of
  // a-d: 1, 3, 2, 2 ms.
  EXPECT_EQ(summary_row, "5,4,3,1,0.3333,2,1,0,1,0.5000,4.0750,6.0000,2.0000,0.8165,2.0000,1");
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
