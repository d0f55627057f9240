// SPDX-License-Identifier: GPL-2.0-or-later
#include "TextureBench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <vector>

#include <vservo/core/Statistics.h>
#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/eval/DetectionRecord.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/io/FrameSource.h>
#include <vservo/io/GroundTruth.h>

namespace vservo::bench {
namespace {

namespace fs = std::filesystem;

template <class Run>
double median_ms(Run &&run, int repeats)
{
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    run();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return percentile(times, 50.0);
}

std::string fixed(double value, int digits)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

/// "| success | median err | max err | median ms |" cells of an evaluation.
std::string cells(const EvaluationSummary &s)
{
  const bool errors = s.point_error.count > 0;
  return std::to_string(s.successes) + "/" + std::to_string(s.trusted) + " | " +
         (errors ? fixed(s.point_error.median, 3) : "-") + " | " + (errors ? fixed(s.point_error.max, 3) : "-") +
         " | " + fixed(s.runtime.median, 2);
}

std::vector<Frame> read_frames(const fs::path &folder)
{
  std::vector<Frame> frames;
  FrameSource source({folder.string()});
  while (std::optional<Frame> frame = source.next())
    if (!frame->image.empty())
      frames.push_back(std::move(*frame));
  return frames;
}

}  // namespace

void print_tracking_rows(MarkerDetector &detector, const std::string &sequence, const fs::path &folder,
                         const fs::path &ground_truth, int repeats)
{
  const std::vector<GroundTruthFrame> truth = load_ground_truth(ground_truth);
  const std::vector<Frame> frames = read_frames(folder);
  std::vector<DetectionRecord> sequential, small_motion;
  MarkerDetection previous;
  for (const Frame &frame : frames) {
    MarkerDetection tracked;
    const double ms = median_ms([&] { tracked = detector.track(frame.image, previous); }, repeats);
    sequential.push_back(to_detection_record(frame.name, tracked, ms));
    previous = tracked;

    MarkerDetection seed = detector.detect(frame.image);
    if (seed.found && seed.artwork_to_image) {
      const cv::Matx33d moved(1, 0, 8, 0, 1, -6, 0, 0, 1);
      seed.artwork_to_image = moved * *seed.artwork_to_image;
    }
    MarkerDetection step;
    const double step_ms = median_ms([&] { step = detector.track(frame.image, seed); }, repeats);
    small_motion.push_back(to_detection_record(frame.name, step, step_ms));
  }
  std::cout << "\n**Marker `texture`, tracking mode on " << sequence << "**\n\n"
            << "| mode | success | median err px | max err px | median ms |\n|---|---|---|---|---|\n"
            << "| from the previous frame (as `vservo detect --track`) | "
            << cells(evaluate(sequential, truth, 5.0).summary) << " |\n"
            << "| from the frame's own detection moved by 10 px (small motion) | "
            << cells(evaluate(small_motion, truth, 5.0).summary) << " |\n";
}

void print_feature_comparison(const std::string &reference, const fs::path &real, int repeats)
{
  std::cout << "\n**Marker `texture`: keypoint types** (the same pipeline, only `--features` differs; full-frame "
               "detection)\n\n| features | sequence | success | median err px | max err px | median ms |\n"
               "|---|---|---|---|---|---|\n";
  for (const std::string features : {"orb", "akaze", "sift"}) {
    const auto detector = make_detector("texture", "", {{"reference", reference}, {"features", features}});
    for (const std::string sequence : {"marker_corny", "marker_corny_hard"}) {
      if (!fs::is_directory(real / sequence))
        continue;
      std::cerr << "vservo_bench: texture with " << features << " on " << sequence << '\n';
      std::vector<DetectionRecord> records;
      for (const Frame &frame : read_frames(real / sequence)) {
        MarkerDetection d;
        const double ms = median_ms([&] { d = detector->detect(frame.image); }, repeats);
        records.push_back(to_detection_record(frame.name, d, ms));
      }
      const auto truth = load_ground_truth(real / "ground_truth" / (sequence + ".csv"));
      std::cout << "| " << features << " | " << sequence << " | " << cells(evaluate(records, truth, 5.0).summary)
                << " |\n";
    }
  }
}

}  // namespace vservo::bench
