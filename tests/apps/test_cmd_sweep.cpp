// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo sweep`: every dt of the sweep for each point count, the table and the plot.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/SharedData.h"
#include "support/TestFiles.h"

namespace vservo {
namespace {

TEST(VservoCommand, SweepRunsEveryDtAndWritesTheTableAndPlot)
{
  const test::ScratchDirectory scratch;
  const auto dir = scratch / "sweep";  // not there yet: sweep makes it
  const std::filesystem::path motion = test::source_dir() / "data" / "motions" / "fast.txt";
  const test::CommandResult r =
      test::run_vservo("sweep --motion " + motion.string() + " --points 1,3 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::first_line(dir / "sweep.csv"), "motion,points,dt,max_err_px,rms_err_px,saturated_steps,tracked,robot");
  std::ifstream in(dir / "sweep.csv");
  std::string line;
  std::getline(in, line);
  int rows_1 = 0, rows_3 = 0;
  bool has_dt_1 = false, has_dt_005 = false;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string motion, points, dt;
    std::getline(fields, motion, ',');
    std::getline(fields, points, ',');
    std::getline(fields, dt, ',');
    (points == "1" ? rows_1 : rows_3)++;
    has_dt_1 = has_dt_1 || dt == "1";
    has_dt_005 = has_dt_005 || dt == "0.05";
  }
  EXPECT_GE(rows_1, 20);  // 1.00 .. 0.05 is 20 values
  EXPECT_GE(rows_3, 20);
  EXPECT_TRUE(has_dt_1);
  EXPECT_TRUE(has_dt_005);
  EXPECT_GT(std::filesystem::file_size(dir / "sweep.png"), 1000u);
}

}  // namespace
}  // namespace vservo
