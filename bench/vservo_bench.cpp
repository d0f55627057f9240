// vservo_bench: every registered detector on every real sequence, evaluated against the ground
// truth, timed on one core against the classical baseline; Markdown tables on stdout.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "AprilTagBench.h"
#include "ClassicalColorBaseline.h"
#include "ClassicalLineBaseline.h"
#include "TextureBaseline.h"
#include "TextureBench.h"
#include "apps/CommandLine.h"
#include "features/ColorMarkerDetector.h"
#include "features/DetectorFactory.h"
#include "features/TextureMarkerDetector.h"
#include "sim/DetectionEvaluation.h"
#include "sim/FrameSource.h"
#include "sim/GroundTruth.h"

namespace {

namespace fs = std::filesystem;
using vservo::MarkerDetection;

struct Sequence {
  std::string name;
  fs::path frames;
  fs::path ground_truth;
};

/// Which real sequences show which detector's marker (the folder name starts with the prefix).
const std::map<std::string, std::string> &sequence_prefixes()
{
  static const std::map<std::string, std::string> prefixes{{"color", "marker_color"},
                                                           {"thinline", "marker_thinline"},
                                                           {"thickline", "marker_thickline"},
                                                           {"texture", "marker_corny"}};
  return prefixes;
}

bool shows_marker(const std::string &sequence, const std::string &detector)
{
  const auto prefix = sequence_prefixes().find(detector);
  if (prefix == sequence_prefixes().end())
    return false;
  const std::string &p = prefix->second;
  return sequence.compare(0, p.size(), p) == 0 && (sequence.size() == p.size() || sequence[p.size()] == '_');
}

/// The classical pipeline each detector is timed against, where the project has one.
using Baseline = std::function<MarkerDetection(const cv::Mat &)>;
const std::map<std::string, Baseline> &baselines()
{
  static const std::map<std::string, Baseline> table{{"color", vservo::bench::classical_color_detect},
                                                     {"thinline", vservo::bench::classical_line_detect},
                                                     {"thickline", vservo::bench::classical_line_detect}};
  return table;
}

std::vector<Sequence> find_sequences(const fs::path &real)
{
  std::vector<Sequence> sequences;
  for (const auto &entry : fs::directory_iterator(real)) {
    if (!entry.is_directory())
      continue;
    const std::string name = entry.path().filename().string();
    const fs::path truth = real / "ground_truth" / (name + ".csv");
    if (fs::is_regular_file(truth))
      sequences.push_back({name, entry.path(), truth});
  }
  std::sort(sequences.begin(), sequences.end(), [](const Sequence &a, const Sequence &b) { return a.name < b.name; });
  return sequences;
}

/// Median over `repeats` runs, in ms: the median resists the scheduler's occasional hiccup.
double median_ms(const std::function<void()> &run, int repeats)
{
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    run();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return vservo::percentile(times, 50.0);
}

struct SequenceRun {
  std::vector<vservo::DetectionRecord> records;
  std::vector<double> baseline_ms;
};

/// Runs `detector` (and `baseline`) on every frame; `repeats` timed runs each (1 when only the
/// answers matter).
SequenceRun run_sequence(vservo::MarkerDetector &detector, const Baseline *baseline, const Sequence &sequence,
                         int repeats)
{
  SequenceRun run;
  vservo::FrameSource frames({sequence.frames.string()});
  while (std::optional<vservo::Frame> frame = frames.next()) {
    if (frame->image.empty()) {
      std::cerr << "vservo_bench: unreadable frame " << sequence.name << "/" << frame->name << ": " << frame->error
                << '\n';
      run.records.push_back({frame->name, vservo::DetectionStatus::unreadable, std::nullopt, {}, {}});
      continue;
    }
    MarkerDetection detection;
    const double ms = median_ms([&] { detection = detector.detect(frame->image); }, std::max(repeats, 1));
    run.records.push_back(vservo::to_detection_record(frame->name, detection, ms));
    if (baseline)
      run.baseline_ms.push_back(median_ms([&] { (*baseline)(frame->image); }, repeats));
  }
  return run;
}

std::string fixed(double value, int digits)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

/// One table: `detector` (registered as `detector_name`) on the sequences of its marker, timed
/// against `baseline` when given.
void print_marker_table(const std::string &title, const std::string &detector_name, vservo::MarkerDetector &detector,
                        const Baseline *baseline_fn, const std::vector<Sequence> &sequences, int repeats)
{
  std::cout << "\n" << title << "\n\n"
            << "| sequence | frames | success | median err px | max err px | mean ± std ms | median ms | baseline ms | "
               "speed ratio |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Sequence &sequence : sequences) {
    if (!shows_marker(sequence.name, detector_name))
      continue;
    std::cerr << "vservo_bench: " << detector_name << " on " << sequence.name << '\n';
    const SequenceRun run = run_sequence(detector, baseline_fn, sequence, repeats);
    const vservo::EvaluationSummary s =
        vservo::evaluate(run.records, vservo::load_ground_truth(sequence.ground_truth), 5.0).summary;
    const bool errors = s.point_error.count > 0;
    std::cout << "| " << sequence.name << " | " << s.frames << " | " << s.successes << "/" << s.trusted << " | "
              << (errors ? fixed(s.point_error.median, 3) : "-") << " | " << (errors ? fixed(s.point_error.max, 3) : "-")
              << " | " << fixed(s.runtime.mean, 3) << " ± " << fixed(s.runtime.std, 3) << " | "
              << fixed(s.runtime.median, 3) << " | ";
    if (!run.baseline_ms.empty()) {
      const double base = vservo::percentile(run.baseline_ms, 50.0);
      std::cout << fixed(base, 2) << " | " << fixed(base / s.runtime.median, 1) << "× |\n";
    } else {
      std::cout << "- | - |\n";
    }
  }
}

void print_false_positives(const std::vector<std::string> &detectors, const std::vector<Sequence> &sequences,
                           const std::map<std::string, vservo::ParameterOverrides> &overrides)
{
  std::cout << "\n**False positives on the other markers' sequences**\n\n| detector | sequence | frames | found |\n"
               "|---|---|---|---|\n";
  for (const std::string &name : detectors) {
    std::unique_ptr<vservo::MarkerDetector> detector =
        vservo::make_detector(name, "", overrides.count(name) ? overrides.at(name) : vservo::ParameterOverrides{});
    for (const Sequence &sequence : sequences) {
      if (shows_marker(sequence.name, name))
        continue;
      std::cerr << "vservo_bench: " << name << " on " << sequence.name << " (false positives)\n";
      const SequenceRun run = run_sequence(*detector, nullptr, sequence, 1);
      const auto found = std::count_if(run.records.begin(), run.records.end(), [](const vservo::DetectionRecord &r) {
        return r.status == vservo::DetectionStatus::found;
      });
      std::cout << "| " << name << " | " << sequence.name << " | " << run.records.size() << " | " << found << " |\n";
    }
  }
}

}  // namespace

int main(int argc, char **argv)
{
  using vservo::cli::CommandLine;
  CommandLine cl("vservo_bench",
                 "Runs every registered detector on every sequence folder of DIR that has DIR/ground_truth/<seq>.csv,\n"
                 "evaluates it (success: every point within 5 px on a trusted frame) and times it on one core\n"
                 "against the classical baseline on the same frames. Prints Markdown tables per marker, then\n"
                 "the false positives of each detector on the other markers' sequences.");
  cl.value("real", "DIR", "folder of real sequences, e.g. ../shared/data/real")
      .value("repeats", "N", "timed runs per frame (the median is reported)", "7")
      .repeated("marker", "NAME", "only this detector (repeatable); default: every registered one")
      .value("reference", "IMG", "the texture marker's artwork; default: DIR/../markers/Marker3.ppm", std::nullopt, true);
  try {
    if (!cl.parse(std::vector<std::string>(argv + 1, argv + argc)))
      return 0;
    const long repeats = cl.integer("repeats");
    if (repeats < 1)
      throw vservo::cli::UsageError("vservo_bench: --repeats must be at least 1");
    const fs::path real = cl.text("real");
    if (!fs::is_directory(real))
      throw std::runtime_error("--real " + real.string() + ": not a directory");
    const std::vector<Sequence> sequences = find_sequences(real);
    if (sequences.empty())
      throw std::runtime_error("no sequence folder with a ground_truth/<sequence>.csv in " + real.string());

    // One core: the figures are per-core costs, comparable between machines and methods.
    cv::setNumThreads(1);
    std::vector<std::string> detectors = vservo::detector_names();
    if (!cl.all("marker").empty()) {
      for (const std::string &name : cl.all("marker"))
        if (std::find(detectors.begin(), detectors.end(), name) == detectors.end())
          throw vservo::cli::UsageError("vservo_bench: unknown --marker '" + name + "'");
      detectors = cl.all("marker");
    }
    std::cout << "`vservo_bench --real " << real.string() << "`: " << repeats
              << " timed runs per frame on one core, a frame's time is their median; success = every point within "
                 "5 px on a trusted frame.\n";
    // The texture marker's artwork is third-party data: read from the shared folder by path.
    const std::string reference =
        cl.has("reference") ? cl.text("reference") : (real.parent_path() / "markers" / "Marker3.ppm").string();
    const std::map<std::string, vservo::ParameterOverrides> overrides{{"texture", {{"reference", reference}}}};
    for (const std::string &name : detectors) {
      const vservo::ParameterOverrides options = overrides.count(name) ? overrides.at(name) : vservo::ParameterOverrides{};
      const std::unique_ptr<vservo::MarkerDetector> detector = vservo::make_detector(name, "", options);
      const auto baseline = baselines().find(name);
      const Baseline texture_baseline =
          name == "texture" ? vservo::bench::classical_texture_baseline(vservo::read_texture_reference(reference)) : nullptr;
      print_marker_table("**Marker `" + name + "`**", name, *detector,
                         name == "texture"                 ? &texture_baseline
                         : baseline == baselines().end() ? nullptr
                                                         : &baseline->second,
                         sequences, static_cast<int>(repeats));
      if (name == "texture") {
        for (const Sequence &sequence : sequences)
          if (shows_marker(sequence.name, name))
            vservo::bench::print_tracking_rows(*detector, sequence.name, sequence.frames, sequence.ground_truth,
                                               static_cast<int>(repeats));
        vservo::bench::print_feature_comparison(reference, real, static_cast<int>(repeats));
      }
      if (name == "apriltag")
        vservo::bench::print_apriltag_benchmark(static_cast<int>(repeats));
    }
    if (std::find(detectors.begin(), detectors.end(), "color") != detectors.end()) {
      // What the colour marker's perspective correction buys and costs: the same detector
      // reporting the disc centroids themselves.
      vservo::ColorMarkerParams uncorrected;
      uncorrected.perspective_correction = false;
      vservo::ColorMarkerDetector centroids_only(uncorrected);
      print_marker_table("**Marker `color` without perspective correction** (points = disc centroids)", "color",
                         centroids_only, nullptr, sequences, static_cast<int>(repeats));
    }
    print_false_positives(detectors, sequences, overrides);
    return 0;
  } catch (const vservo::cli::UsageError &e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception &e) {
    std::cerr << "vservo_bench: error: " << e.what() << '\n';
    return 1;
  }
}
