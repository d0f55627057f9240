// SPDX-License-Identifier: GPL-2.0-or-later
// The line-grid detectors on the real sequences, full frame and tracking mode, per frame:
// google-benchmark reports CPU time next to wall time, which stays meaningful when the
// machine is shared. Frames come from ../shared/data/real (run from the repository root, or
// set VSERVO_SHARED_DATA to the data folder); without them the benchmarks report an error.

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <vservo/features/DetectorFactory.h>

namespace {

namespace fs = std::filesystem;

struct LineSequence {
  const char *marker;
  const char *folder;
};
constexpr std::array<LineSequence, 4> kSequences = {{{"thinline", "marker_thinline"},
                                                     {"thinline", "marker_thinline_hard"},
                                                     {"thickline", "marker_thickline"},
                                                     {"thickline", "marker_thickline_hard"}}};

fs::path real_data()
{
  if (const char *env = std::getenv("VSERVO_SHARED_DATA"))
    return fs::path(env) / "real";
  return fs::path("..") / "shared" / "data" / "real";
}

std::vector<cv::Mat> frames_of(const std::string &folder)
{
  std::vector<fs::path> paths;
  const fs::path dir = real_data() / folder;
  if (fs::is_directory(dir))
    for (const auto &entry : fs::directory_iterator(dir))
      paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  std::vector<cv::Mat> frames;
  for (const fs::path &p : paths)
    if (cv::Mat image = cv::imread(p.string()); !image.empty())
      frames.push_back(image);
  return frames;
}

// One detection per iteration, cycling through the sequence's frames in order; in tracking
// mode each frame starts from the previous frame's answer, as `vservo detect --track` does.
void run(benchmark::State &state, bool tracking)
{
  // One core, restored afterwards: the later benchmarks of this binary (the closed-loop step)
  // run with OpenCV's default threads, as the loop itself does.
  struct OneCore {
    int before = cv::getNumThreads();
    OneCore() { cv::setNumThreads(1); }
    ~OneCore() { cv::setNumThreads(before); }
  } const one_core;
  const LineSequence &sequence = kSequences.at(static_cast<std::size_t>(state.range(0)));
  const std::vector<cv::Mat> frames = frames_of(sequence.folder);
  if (frames.empty()) {
    state.SkipWithError(("no frames in " + (real_data() / sequence.folder).string()).c_str());
    return;
  }
  const std::unique_ptr<vservo::MarkerDetector> detector = vservo::make_detector(sequence.marker);
  std::vector<vservo::MarkerDetection> previous(frames.size());
  for (std::size_t k = 1; k < frames.size(); ++k)
    previous[k] = detector->detect(frames[k - 1]);
  std::size_t k = 0;
  for (auto _ : state) {
    vservo::MarkerDetection d = tracking ? detector->track(frames[k], previous[k]) : detector->detect(frames[k]);
    benchmark::DoNotOptimize(d);
    k = (k + 1) % frames.size();
  }
  state.SetLabel(std::string(sequence.marker) + " on " + sequence.folder);
}

void BM_LineGridFullFrame(benchmark::State &state) { run(state, false); }
void BM_LineGridTracking(benchmark::State &state) { run(state, true); }

BENCHMARK(BM_LineGridFullFrame)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LineGridTracking)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
