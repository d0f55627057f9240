// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// vservo_bench's AprilTag table: runtime per frame and corner error on ViSP's own benchmark
// images (visp-images-data AprilTag/benchmark), every family.

#include <ostream>

namespace vservo::bench {

/// Skips (one line) when visp-images-data is not installed. With `csv`, also writes its rows
/// there: family,resolution,tags_found,max_corner_err_px,median_ms (the corner error is
/// measured at 640x480, where the benchmark gives the corners; empty when a tag is missing).
void print_apriltag_benchmark(int repeats, std::ostream *csv = nullptr);

}  // namespace vservo::bench
