// SPDX-License-Identifier: GPL-2.0-or-later
// `vservo sensitivity`: a tiny sweep writes the contract files (header, values, table, plots),
// and unknown factors and markers are refused.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/io/CsvCells.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::run_vservo;

TEST(SensitivityCommand, TinySweepWritesTheContractFiles)
{
  const test::ScratchDirectory scratch;
  const fs::path dir = scratch / "out";
  const auto r = run_vservo("sensitivity --marker color --factors noise_sigma --values 0,40 --samples 1 --out " +
                            dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> lines = test::read_lines(dir / "sensitivity.csv");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "marker,factor,value,samples,success_rate,median_err_px,p95_err_px,median_ms");
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> cells = csv::split_cells(lines[k]);
    ASSERT_EQ(cells.size(), 8u) << lines[k];
    EXPECT_EQ(cells[0], "color");
    EXPECT_EQ(cells[1], "noise_sigma");
    EXPECT_EQ(cells[2], k == 1 ? "0" : "40");
    EXPECT_EQ(cells[3], "1");
    const double success = std::stod(cells[4]);
    EXPECT_TRUE(success == 0.0 || success == 1.0);
    EXPECT_GT(std::stod(cells[7]), 0.0);  // a measured time
    if (k == 1) {
      // The nominal view, clean: found, and far more precise than the 5 px tolerance.
      EXPECT_EQ(success, 1.0);
      EXPECT_LT(std::stod(cells[5]), 0.3);
      EXPECT_LE(std::stod(cells[5]), std::stod(cells[6]));
    }
  }
  const std::vector<std::string> table = test::read_lines(dir / "stops_working_at.md");
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[0], "| factor (swept range, nominal) | color |");
  EXPECT_EQ(table[2].rfind("| noise_sigma (0–40, 0) |", 0), 0u) << table[2];
  EXPECT_TRUE(fs::exists(dir / "noise_sigma.png"));
}

TEST(SensitivityCommand, RejectsUnknownFactorsAndMarkers)
{
  const test::ScratchDirectory scratch;
  const std::string out = " --out " + (scratch / "out").string();
  const auto factor = run_vservo("sensitivity --marker color --factors tilt" + out);
  EXPECT_EQ(factor.exit_code, 2);
  EXPECT_NE(factor.output.find("tilt_x_deg"), std::string::npos) << factor.output;  // lists the factors
  const auto values = run_vservo("sensitivity --marker color --values 1,2" + out);
  EXPECT_EQ(values.exit_code, 2);
  const auto marker = run_vservo("sensitivity --marker colour" + out);
  EXPECT_EQ(marker.exit_code, 2);
}

}  // namespace
}  // namespace vservo
