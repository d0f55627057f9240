// SPDX-License-Identifier: GPL-2.0-or-later
// Fuzz target: the ground-truth CSV loader either rejects the file with an error or
// returns rows whose numbers are all finite and whose flags are consistent.

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "FuzzTarget.h"
#include <vservo/io/GroundTruth.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::filesystem::path scratch = fuzz_input_file(data, size, "gt", ".csv");
  try {
    for (const vservo::GroundTruthFrame &row : vservo::load_ground_truth(scratch)) {
      VSERVO_FUZZ_CHECK(!row.frame.empty());
      VSERVO_FUZZ_CHECK(!row.trusted || (row.visible && row.geometry));
      if (row.geometry) {
        for (const cv::Point2d &p : row.geometry->points)
          VSERVO_FUZZ_CHECK(std::isfinite(p.x) && std::isfinite(p.y));
        VSERVO_FUZZ_CHECK(std::isfinite(row.geometry->center.x) && std::isfinite(row.geometry->center.y));
      }
    }
  } catch (const std::runtime_error &) {
  }
  return 0;
}
