// The sensitivity study: its factors and samples, the "stops working at" rule on hand-made
// rows, and a tiny sweep through the command (header, values, table, plots).

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/CommandRunner.h"
#include "support/ScratchDirectory.h"
#include "support/TestFiles.h"
#include <vservo/synth/SensitivityReport.h>
#include <vservo/synth/SensitivitySweep.h>
#include <vservo/io/CsvCells.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo {
namespace {

namespace fs = std::filesystem;
using test::run_vservo;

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

TEST(SensitivityFactors, CoverTheIssuesRangesAndSweepTheirNominal)
{
  const std::vector<SensitivityFactor> factors = sensitivity_factors();
  ASSERT_EQ(factors.size(), 13u);
  const auto range = [&](const std::string &name) {
    const SensitivityFactor f = sensitivity_factor(name);
    EXPECT_NE(std::find(f.values.begin(), f.values.end(), f.nominal), f.values.end()) << name;
    return std::make_pair(*std::min_element(f.values.begin(), f.values.end()),
                          *std::max_element(f.values.begin(), f.values.end()));
  };
  EXPECT_EQ(range("roll_deg"), std::make_pair(0.0, 360.0));
  EXPECT_EQ(range("tilt_x_deg"), std::make_pair(0.0, 85.0));
  EXPECT_EQ(range("tilt_y_deg"), std::make_pair(0.0, 85.0));
  EXPECT_EQ(range("distance_m"), std::make_pair(0.15, 2.5));
  EXPECT_EQ(range("gain"), std::make_pair(0.1, 3.0));
  EXPECT_EQ(range("blur_sigma_px"), std::make_pair(0.0, 6.0));
  EXPECT_EQ(range("motion_blur_px"), std::make_pair(0.0, 40.0));
  EXPECT_EQ(range("noise_sigma"), std::make_pair(0.0, 40.0));
  EXPECT_EQ(range("jpeg_quality"), std::make_pair(5.0, 100.0));
  range("gamma");
  range("gradient");
  range("position_u");
  range("position_v");
  EXPECT_THROW(sensitivity_factor("tilt"), std::invalid_argument);
}

TEST(SensitivitySamples, AreDeterministicJitteredAndSetTheFactorExactly)
{
  const SensitivityFactor tilt = sensitivity_factor("tilt_x_deg");
  const std::vector<SensitivitySample> a = sensitivity_samples(tilt, 4, 5, 1), b = sensitivity_samples(tilt, 4, 5, 1);
  ASSERT_EQ(a.size(), 5u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].view.tilt_x_deg, 40.0);
    EXPECT_EQ(a[k].view.tilt_y_deg, b[k].view.tilt_y_deg);
    EXPECT_EQ(a[k].conditions.sensor.noise_seed, b[k].conditions.sensor.noise_seed);
    EXPECT_LE(std::abs(a[k].view.tilt_y_deg), 2.0);
    EXPECT_LE(cv::norm(a[k].view.centre_px - cv::Point2d(512, 384)), 4.0 * std::sqrt(2.0));
    EXPECT_NEAR(a[k].view.distance_m, 0.5, 0.005);
  }
  EXPECT_NE(a[0].view.tilt_y_deg, a[1].view.tilt_y_deg);
  EXPECT_NE(sensitivity_samples(tilt, 4, 5, 2)[0].view.tilt_y_deg, a[0].view.tilt_y_deg);
  // Position: one sample per grid point of the other coordinate, all of the plate in view.
  SyntheticScene scene(course_camera(), make_marker_artwork(MarkerKind::texture), draw_default_background());
  for (const std::string name : {"position_u", "position_v"}) {
    const SensitivityFactor f = sensitivity_factor(name);
    for (std::size_t v = 0; v < f.values.size(); ++v) {
      const std::vector<SensitivitySample> s = sensitivity_samples(f, v, 5, 1);
      ASSERT_EQ(s.size(), f.cross_grid.size());
      for (const SensitivitySample &sample : s) {
        EXPECT_EQ(name == "position_u" ? sample.view.centre_px.x : sample.view.centre_px.y, f.values[v]);
        EXPECT_TRUE(scene.ground_truth(sample.view, "f").visible) << name << " = " << f.values[v];
      }
    }
  }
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
  EXPECT_EQ(out.str(), std::string(kSensitivityHeader) + "\ncolor,gain,0.5,5,0.8,0.05,0.125,1.25\n"
                                                         "color,distance_m,0.15,0,,,,\n");
}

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
