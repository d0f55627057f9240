// SPDX-License-Identifier: GPL-2.0-or-later
// The colour marker's parameter file: the shipped one, bad files named with their key, and
// command-line overrides.

#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/ScratchDirectory.h"
#include "support/ShippedConfig.h"
#include "support/TestFiles.h"
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/color/ColorMarkerParams.h>

namespace vservo {
namespace {

TEST(ColorMarkerParams, ShippedYamlHoldsEveryParameterAtItsDefault)
{
  test::expect_every_parameter_in_shipped_config("color", "color/ColorMarkerParams");
  EXPECT_TRUE(load_color_marker_params((test::source_dir() / "data/config/color.yml").string()) == ColorMarkerParams{});
}

void expect_error_mentions(const std::string &path, const std::string &what)
{
  try {
    load_color_marker_params(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ColorMarkerParams, BadFilesAreReportedByNameAndKey)
{
  const test::ScratchDirectory dir;
  const std::string partial = test::write_file(dir / "partial.yml", "%YAML:1.0\nscan_step: 2\n");
  const ColorMarkerParams p = load_color_marker_params(partial);
  EXPECT_EQ(p.scan_step, 2);
  EXPECT_EQ(p.ring_scale, ColorMarkerParams{}.ring_scale);
  expect_error_mentions(test::write_file(dir / "typo.yml", "%YAML:1.0\nscan_stpe: 2\n"), "scan_stpe");
  expect_error_mentions(test::write_file(dir / "text.yml", "%YAML:1.0\nring_scale: wide\n"), "ring_scale");
  expect_error_mentions(test::write_file(dir / "range.yml", "%YAML:1.0\nscan_step: 0\n"), "scan_step");
  expect_error_mentions(test::write_file(dir / "syntax.yml", "scan_step: [\n"), "YAML");
  expect_error_mentions("/nonexistent/color.yml", "no such file");
  EXPECT_THROW(make_detector("color", "/nonexistent/color.yml"), std::runtime_error);
}

TEST(ColorMarkerParams, CommandLineOverridesReplaceFileValues)
{
  const test::ScratchDirectory dir;
  const std::string file = test::write_file(dir / "override.yml", "%YAML:1.0\nscan_step: 2\nring_scale: 1.5\n");
  const ColorMarkerParams p = load_color_marker_params(file, {{"scan_step", "3"}});
  EXPECT_EQ(p.scan_step, 3);
  EXPECT_EQ(p.ring_scale, 1.5);
  EXPECT_THROW(load_color_marker_params("", {{"scan_step", "x"}}), std::runtime_error);
  EXPECT_THROW(make_detector("color", "", {{"no_such_parameter", "1"}}), std::runtime_error);
  EXPECT_EQ(load_color_marker_params("") == ColorMarkerParams{}, true);
}

}  // namespace
}  // namespace vservo
