#pragma once
// vservo_bench's AprilTag table: runtime per frame and corner error on ViSP's own benchmark
// images (visp-images-data AprilTag/benchmark), every family.

namespace vservo::bench {

/// Skips (one line) when visp-images-data is not installed.
void print_apriltag_benchmark(int repeats);

}  // namespace vservo::bench
