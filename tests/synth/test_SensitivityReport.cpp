// SPDX-License-Identifier: GPL-2.0-or-later
// The sensitivity study's report on hand-made rows: the "stops working at" rule, its table, and
// the CSV with empty cells for undefined figures.

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/synth/SensitivityReport.h>
#include <vservo/synth/SensitivitySweep.h>

namespace vservo {
namespace {

SensitivityRow row(const std::string &marker, const std::string &factor, double value, double success,
                   std::size_t samples = 5)
{
  SensitivityRow r;
  r.marker = marker;
  r.factor = factor;
  r.value = value;
  r.samples = samples;
  r.success_rate = success;
  return r;
}

TEST(StopsWorkingAt, WalksAwayFromTheNominalOnEachSide)
{
  const SensitivityFactor distance = sensitivity_factor("distance_m");  // 0.15 .. 2.5, nominal 0.5
  std::vector<SensitivityRow> rows;
  for (const double v : distance.values) {
    // Fails at 0.2 and below, and from 1.6 on except a lucky 2.0; 0.25 had nothing in view.
    const double success = v <= 0.2 ? 0.2 : (v >= 1.6 && v != 2.0 ? 0.6 : 1.0);
    rows.push_back(row("m", "distance_m", v, success, v == 0.25 ? 0 : 5));
  }
  StopsWorkingAt s = stops_working_at(distance, rows, "m");
  EXPECT_FALSE(s.fails_at_nominal);
  ASSERT_TRUE(s.below && s.above);
  EXPECT_EQ(*s.below, 0.2);
  EXPECT_EQ(*s.above, 1.6);

  const SensitivityFactor jpeg = sensitivity_factor("jpeg_quality");  // 100 down to 5
  rows.clear();
  for (const double v : jpeg.values)
    rows.push_back(row("m", "jpeg_quality", v, v <= 20 ? 0.8 : 0.9));  // 0.9 is still working
  s = stops_working_at(jpeg, rows, "m");
  EXPECT_FALSE(s.has_above);
  ASSERT_TRUE(s.below);
  EXPECT_EQ(*s.below, 20.0);

  rows.clear();
  for (const double v : jpeg.values)
    rows.push_back(row("m", "jpeg_quality", v, 1.0));
  EXPECT_FALSE(stops_working_at(jpeg, rows, "m").below);
  rows[0].success_rate = 0.0;
  EXPECT_TRUE(stops_working_at(jpeg, rows, "m").fails_at_nominal);

  std::ostringstream table;
  rows.push_back(row("n", "jpeg_quality", 100, 1.0));
  rows.push_back(row("n", "jpeg_quality", 10, 0.0));
  write_stops_working_markdown(table, {jpeg}, {"m", "n"}, rows);
  EXPECT_EQ(table.str(), "| factor (swept range, nominal) | m | n |\n|---|---|---|\n"
                         "| jpeg_quality (5–100, 100) | fails at nominal | 10 |\n");
}

TEST(SensitivityCsv, EmptyCellsForUndefinedFigures)
{
  std::ostringstream out;
  SensitivityRow found = row("color", "gain", 0.5, 0.8);
  found.median_err_px = 0.05;
  found.p95_err_px = 0.125;
  found.median_ms = 1.25;
  write_sensitivity_csv(out, {found, row("color", "distance_m", 0.15, 0.0, 0)});
  EXPECT_EQ(out.str(), sensitivity_header() + "\ncolor,gain,0.5,5,0.8,0.05,0.125,1.25\n"
                                                         "color,distance_m,0.15,0,,,,\n");
}

}  // namespace
}  // namespace vservo
