// SPDX-License-Identifier: GPL-2.0-or-later
// The line-grid markers' parameters: the shipped files, and bad files and values named.

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/ScratchDirectory.h"
#include "support/ShippedConfig.h"
#include "support/TestFiles.h"
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/linegrid/LineGridDetector.h>
#include <vservo/features/linegrid/LineGridParams.h>

namespace vservo {
namespace {

TEST(LineGridParams, ShippedConfigsHoldEveryParameterAtItsDefault)
{
  for (const std::string name : {"thinline", "thickline"}) {
    test::expect_every_parameter_in_shipped_config(name, "linegrid/LineGridParams");
    const auto path = test::source_dir() / "data" / "config" / (name + ".yml");
    EXPECT_TRUE(load_line_grid_params(path.string(), default_line_grid_params("thinline")) ==
                default_line_grid_params(name))
        << path;
  }
}

TEST(LineGridParams, BadFilesAndValuesNameTheProblem)
{
  const test::ScratchDirectory dir;
  const LineGridParams defaults = default_line_grid_params("thinline");
  try {
    load_line_grid_params(test::write_file(dir / "unknown.yml", "%YAML:1.0\nblackhat_kernal: 5\n"), defaults);
    FAIL() << "unknown key accepted";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("blackhat_kernal"), std::string::npos) << e.what();
  }
  try {
    load_line_grid_params(test::write_file(dir / "even.yml", "%YAML:1.0\nblackhat_kernel: 6\n"), defaults);
    FAIL() << "even kernel accepted";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("blackhat_kernel"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_line_grid_params((dir / "missing.yml").string(), defaults), std::runtime_error);
  EXPECT_EQ(load_line_grid_params("", defaults, {{"min_side", "55"}}).min_side, 55.0);
  EXPECT_THROW(make_detector("thinline", "", {{"no_such_parameter", "1"}}), std::exception);
  // The bar cannot be found with the wide search off.
  LineGridParams no_wide = default_line_grid_params("thickline");
  no_wide.wide_search_level = 0;
  EXPECT_THROW(LineGridDetector(thick_line_marker(), no_wide), std::invalid_argument);
}

}  // namespace
}  // namespace vservo
