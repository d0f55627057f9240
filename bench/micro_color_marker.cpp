// SPDX-License-Identifier: GPL-2.0-or-later
// What the colour marker's perspective correction costs: the homography fit from four disc
// centroids with and without the correction (vservo_microbench --benchmark_filter=ColorMarkerFit).

#include <array>

#include <benchmark/benchmark.h>

#include <vservo/features/color/ColorMarkerLayout.h>

namespace {

void BM_ColorMarkerFit(benchmark::State &state)
{
  // Disc centroids of a plate seen obliquely (marker_color_hard_49-like spacing).
  const std::array<cv::Point2d, 4> centroids{cv::Point2d(437.2, 301.4), cv::Point2d(412.8, 182.1),
                                             cv::Point2d(488.3, 186.9), cv::Point2d(508.6, 297.2)};
  const bool correct = state.range(0) != 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(vservo::color_marker::fit_marker(centroids, correct));
  state.SetLabel(correct ? "with perspective correction" : "centroids only");
}
BENCHMARK(BM_ColorMarkerFit)->Arg(0)->Arg(1);

}  // namespace
