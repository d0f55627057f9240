// SPDX-License-Identifier: GPL-2.0-or-later
// vservo_bench: every registered detector on every real sequence, evaluated against the ground
// truth, timed on one core against the classical baseline; Markdown tables on stdout (and CSV
// files with --csv).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "AprilTagBench.h"
#include "ClassicalColorBaseline.h"
#include "ClassicalLineBaseline.h"
#include "LoopViewBench.h"
#include "TextureBaseline.h"
#include "TextureBench.h"
#include <vservo/core/Statistics.h>
#include <vservo/eval/DetectionCsv.h>
#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/features/color/ColorMarkerDetector.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerKind.h>
#include <vservo/features/texture/TextureMarkerDetector.h>
#include <vservo/io/CommandLine.h>
#include <vservo/io/CsvCells.h>
#include <vservo/io/FrameSource.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/io/OutputFiles.h>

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
      run.records.push_back({frame->name, vservo::DetectionStatus::unreadable, std::nullopt, {}, {}, "", ""});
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

/// One row of a marker table: a detector on one sequence, with its baseline's median time.
struct MarkerRow {
  std::string sequence;
  vservo::Evaluation evaluation;
  std::optional<double> baseline_ms;
};

/// `detector` (registered as `detector_name`) on the sequences of its marker, timed against
/// `baseline` when given.
std::vector<MarkerRow> measure_marker(const std::string &detector_name, vservo::MarkerDetector &detector,
                                      const Baseline *baseline_fn, const std::vector<Sequence> &sequences, int repeats)
{
  std::vector<MarkerRow> rows;
  for (const Sequence &sequence : sequences) {
    if (!shows_marker(sequence.name, detector_name))
      continue;
    std::cerr << "vservo_bench: " << detector_name << " on " << sequence.name << '\n';
    const SequenceRun run = run_sequence(detector, baseline_fn, sequence, repeats);
    MarkerRow row{sequence.name, vservo::evaluate(run.records, vservo::load_ground_truth(sequence.ground_truth), 5.0),
                  std::nullopt};
    if (!run.baseline_ms.empty())
      row.baseline_ms = vservo::percentile(run.baseline_ms, 50.0);
    rows.push_back(row);
  }
  return rows;
}

void print_marker_table(const std::string &title, const std::vector<MarkerRow> &rows)
{
  std::cout << "\n" << title << "\n\n"
            << "| sequence | frames | success | median err px | max err px | mean ± std ms | median ms | baseline ms | "
               "speed ratio |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const MarkerRow &row : rows) {
    const vservo::EvaluationSummary &s = row.evaluation.summary;
    const bool errors = s.point_error.count > 0;
    std::cout << "| " << row.sequence << " | " << s.frames << " | " << s.successes << "/" << s.trusted << " | "
              << (errors ? fixed(s.point_error.median, 3) : "-") << " | " << (errors ? fixed(s.point_error.max, 3) : "-")
              << " | " << fixed(s.runtime.mean, 3) << " ± " << fixed(s.runtime.std, 3) << " | "
              << fixed(s.runtime.median, 3) << " | ";
    if (row.baseline_ms)
      std::cout << fixed(*row.baseline_ms, 2) << " | " << fixed(*row.baseline_ms / s.runtime.median, 1) << "× |\n";
    else
      std::cout << "- | - |\n";
  }
}

/// The rows of every marker table, for `--csv`: `variant` tells the plain detector ("") from
/// a variant of it measured for comparison.
void write_marker_csv(std::ostream &out, const std::string &detector, const std::string &variant,
                      const std::vector<MarkerRow> &rows)
{
  for (const MarkerRow &row : rows) {
    const vservo::EvaluationSummary &s = row.evaluation.summary;
    const bool errors = s.point_error.count > 0;
    out << detector << ',' << variant << ',' << vservo::csv::cell(row.sequence) << ',' << s.frames << ',' << s.trusted << ','
        << s.successes << ',' << (errors ? fixed(s.point_error.median, 4) : "") << ','
        << (errors ? fixed(s.point_error.max, 4) : "") << ',' << fixed(s.runtime.mean, 4) << ','
        << fixed(s.runtime.std, 4) << ',' << fixed(s.runtime.median, 4) << ','
        << (row.baseline_ms ? fixed(*row.baseline_ms, 4) : "") << ','
        << (row.baseline_ms ? fixed(*row.baseline_ms / s.runtime.median, 3) : "") << '\n';
  }
}

/// The files of --csv DIR; frame_errors.png is the plot `make report` adds to the same folder
/// (tools/plot_frame_errors.py), so that a second run recognises it.
std::vector<vservo::OutputKind> csv_output_kinds()
{
  return {vservo::csv_kind("detection.csv", "detector,variant,sequence"),
          vservo::csv_kind("false_positives.csv", "detector,sequence,frames,found"),
          vservo::csv_kind("apriltag_benchmark.csv", "family,resolution"),
          vservo::csv_kind("*/per_frame.csv", "frame,visible,trusted,found"), vservo::image_kind("frame_errors.png")};
}

/// DIR/<sequence>/per_frame.csv for every row, as `vservo eval` writes it.
void write_per_frame_csvs(const vservo::OutputDirectory &dir, const std::vector<MarkerRow> &rows)
{
  for (const MarkerRow &row : rows) {
    vservo::AtomicTextFile file(dir.file(row.sequence + "/per_frame.csv"));
    vservo::write_per_frame_csv(file.stream(), row.evaluation.frames);
    file.commit();
  }
}

struct FalsePositiveRow {
  std::string detector;
  std::string sequence;
  std::size_t frames;
  long found;
};

std::vector<FalsePositiveRow> measure_false_positives(const std::vector<std::string> &detectors,
                                                      const std::vector<Sequence> &sequences,
                                                      const std::map<std::string, vservo::ParameterOverrides> &overrides)
{
  std::vector<FalsePositiveRow> rows;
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
      rows.push_back({name, sequence.name, run.records.size(), static_cast<long>(found)});
    }
  }
  return rows;
}

void print_false_positives(const std::vector<FalsePositiveRow> &rows)
{
  std::cout << "\n**False positives on the other markers' sequences**\n\n| detector | sequence | frames | found |\n"
               "|---|---|---|---|\n";
  for (const FalsePositiveRow &row : rows)
    std::cout << "| " << row.detector << " | " << row.sequence << " | " << row.frames << " | " << row.found << " |\n";
}

}  // namespace

int main(int argc, char **argv)
{
  using vservo::cli::CommandLine;
  CommandLine cl("vservo_bench",
                 "Runs every registered detector on every sequence folder of DIR that has DIR/ground_truth/<seq>.csv,\n"
                 "evaluates it (success: every point within 5 px on a trusted frame) and times it on one core\n"
                 "against the classical baseline on the same frames. Prints Markdown tables per marker, then\n"
                 "the false positives of each detector on the other markers' sequences. With --loop-motion, first\n"
                 "the textured marker's full-frame detection on the closed loop's rendered views of each motion,\n"
                 "and AprilTag's full-frame and tracking-mode detection on them.",
                 "");
  cl.value("real", "DIR", "folder of real sequences, e.g. ../shared/data/real (needed unless --loop-motion is given)",
           std::nullopt, true)
      .value("repeats", "N", "timed runs per frame (the median is reported)", "7")
      .within({1, 1000, ""})
      .repeated("loop-motion", "FILE", "a motion file whose closed-loop views the texture marker is timed on "
                "(repeatable)", true)
      .value("loop-every", "N", "time every N-th pose of each loop motion", "5")
      .within({1, 100000, ""})
      .repeated("marker", "NAME", "only this detector (repeatable); default: every registered one", true)
      .value("reference", "IMG", "the texture marker's artwork; default: DIR/../markers/Marker3.ppm", std::nullopt, true)
      .value("csv", "DIR", "also write the marker tables to DIR/detection.csv, each sequence's frames to "
             "DIR/<sequence>/per_frame.csv, the false positives to DIR/false_positives.csv and the AprilTag benchmark "
             "to DIR/apriltag_benchmark.csv", std::nullopt, true);
  try {
    if (!cl.parse(std::vector<std::string>(argv + 1, argv + argc)))
      return 0;
    const long repeats = cl.integer("repeats");
    const long every = cl.integer("loop-every");
    if (!cl.has("real") && cl.all("loop-motion").empty())
      throw vservo::cli::UsageError("vservo_bench: give --real DIR, --loop-motion FILE or both");
    // One core: the figures are per-core costs, comparable between machines and methods.
    cv::setNumThreads(1);
    if (!cl.all("loop-motion").empty()) {
      const std::vector<std::string> files = cl.all("loop-motion");
      vservo::bench::print_loop_view_table(std::vector<fs::path>(files.begin(), files.end()), static_cast<int>(every),
                                           static_cast<int>(repeats));
      if (!cl.has("real"))
        return 0;
    }
    const fs::path real = cl.text("real");
    if (!fs::is_directory(real))
      throw std::runtime_error("--real " + real.string() + ": not a directory");
    std::optional<vservo::OutputDirectory> csv_dir;
    std::optional<vservo::AtomicTextFile> detection_csv;
    std::optional<vservo::AtomicTextFile> false_positive_csv;
    std::optional<vservo::AtomicTextFile> apriltag_csv;
    if (cl.has("csv")) {
      csv_dir.emplace(cl.text("csv"), "vservo_bench", csv_output_kinds(), "--csv");
      detection_csv.emplace(csv_dir->file("detection.csv"));
      detection_csv->stream() << "detector,variant,sequence,frames,trusted,success,median_err_px,max_err_px,mean_ms,"
                                 "std_ms,median_ms,baseline_ms,speed_ratio\n";
      false_positive_csv.emplace(csv_dir->file("false_positives.csv"));
      false_positive_csv->stream() << "detector,sequence,frames,found\n";
      apriltag_csv.emplace(csv_dir->file("apriltag_benchmark.csv"));
      apriltag_csv->stream() << "family,resolution,tags_found,max_corner_err_px,median_ms\n";
    }
    const std::vector<Sequence> sequences = find_sequences(real);
    if (sequences.empty())
      throw std::runtime_error("no sequence folder with a ground_truth/<sequence>.csv in " + real.string());

    std::vector<std::string> detectors = vservo::marker_kind_names();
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
      const std::vector<MarkerRow> rows = measure_marker(name, *detector,
                                                         name == "texture"                 ? &texture_baseline
                                                         : baseline == baselines().end() ? nullptr
                                                                                         : &baseline->second,
                                                         sequences, static_cast<int>(repeats));
      print_marker_table("**Marker `" + name + "`**", rows);
      if (detection_csv) {
        write_marker_csv(detection_csv->stream(), name, "", rows);
        write_per_frame_csvs(*csv_dir, rows);
      }
      if (name == "texture") {
        for (const Sequence &sequence : sequences)
          if (shows_marker(sequence.name, name))
            vservo::bench::print_tracking_rows(*detector, sequence.name, sequence.frames, sequence.ground_truth,
                                               static_cast<int>(repeats));
        vservo::bench::print_feature_comparison(reference, real, static_cast<int>(repeats));
      }
      if (name == "apriltag")
        vservo::bench::print_apriltag_benchmark(static_cast<int>(repeats),
                                                apriltag_csv ? &apriltag_csv->stream() : nullptr);
    }
    if (std::find(detectors.begin(), detectors.end(), "color") != detectors.end()) {
      // What the colour marker's perspective correction buys and costs: the same detector
      // reporting the disc centroids themselves.
      vservo::ColorMarkerParams uncorrected;
      uncorrected.perspective_correction = false;
      vservo::ColorMarkerDetector centroids_only(uncorrected);
      const std::vector<MarkerRow> rows =
          measure_marker("color", centroids_only, nullptr, sequences, static_cast<int>(repeats));
      print_marker_table("**Marker `color` without perspective correction** (points = disc centroids)", rows);
      if (detection_csv)
        write_marker_csv(detection_csv->stream(), "color", "centroids", rows);
    }
    const std::vector<FalsePositiveRow> false_positives = measure_false_positives(detectors, sequences, overrides);
    print_false_positives(false_positives);
    if (detection_csv) {
      for (const FalsePositiveRow &row : false_positives)
        false_positive_csv->stream() << row.detector << ',' << vservo::csv::cell(row.sequence) << ',' << row.frames << ',' << row.found
                                     << '\n';
      detection_csv->commit();
      false_positive_csv->commit();
      apriltag_csv->commit();
      csv_dir->commit();
    }
    return 0;
  } catch (const vservo::cli::UsageError &e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception &e) {
    std::cerr << "vservo_bench: error: " << e.what() << '\n';
    return 1;
  }
}
