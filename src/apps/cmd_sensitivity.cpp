// SPDX-License-Identifier: GPL-2.0-or-later
// vservo sensitivity: one factor at a time from the nominal view, for one marker or all,
// with the success rate, point errors and runtime per setting, plots and the "stops
// working at" table.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/Commands.h"
#include "apps/PlotScripts.h"
#include "apps/ProgressLine.h"
#include <vservo/synth/SensitivityReport.h>
#include <vservo/synth/SensitivitySweep.h>
#include <vservo/core/TextList.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerKind.h>
#include <vservo/io/CommandLine.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/synth/SyntheticScene.h>

namespace vservo::cli {
namespace {

std::vector<std::string> factor_names()
{
  std::vector<std::string> names;
  for (const SensitivityFactor &f : sensitivity_factors())
    names.push_back(f.name);
  return names;
}

std::vector<SensitivityFactor> selected_factors(const CommandLine &cl)
{
  std::vector<SensitivityFactor> factors;
  if (!cl.has("factors"))
    factors = sensitivity_factors();
  else
    for (const std::string &name : split_list(cl.text("factors"))) {
      try {
        factors.push_back(sensitivity_factor(name));
      } catch (const std::invalid_argument &e) {
        throw UsageError(std::string("sensitivity: --factors: ") + e.what());
      }
    }
  if (cl.has("values")) {
    if (factors.size() != 1)
      throw UsageError("sensitivity: --values needs exactly one factor in --factors");
    std::vector<double> values;
    for (const std::string &text : split_list(cl.text("values")))
      values.push_back(checked_number(text, factors[0].range, "sensitivity: --values (" + factors[0].name + ")"));
    if (values.empty())
      throw UsageError("sensitivity: --values: expected numbers separated by commas, got ''");
    // The nominal always runs too: the table's walk starts there.
    bool has_nominal = false;
    for (const double v : values)
      has_nominal = has_nominal || v == factors[0].nominal;
    if (!has_nominal)
      values.insert(values.begin(), factors[0].nominal);
    factors[0].values = values;
  }
  return factors;
}

// The markers to run: every marker has its detector and a project artwork.
std::vector<std::string> selected_markers(const std::string &choice)
{
  std::vector<std::string> markers;
  for (const std::string &name : marker_kind_names())
    if (choice == "all" || name == choice)
      markers.push_back(name);
  return markers;
}

/// The views the study renders: refused beyond kMaxWorkItems before any work.
void check_view_count(const std::vector<SensitivityFactor> &factors, std::size_t markers, int samples)
{
  std::size_t views = 0;
  for (const SensitivityFactor &f : factors)
    views += f.values.size() * (f.cross_grid.empty() ? static_cast<std::size_t>(samples) : f.cross_grid.size());
  views *= markers;
  if (views > static_cast<std::size_t>(kMaxWorkItems))
    throw UsageError("sensitivity: " + std::to_string(views) + " views to render (" + std::to_string(markers) +
                     " marker(s), --samples " + std::to_string(samples) + "), more than " +
                     std::to_string(kMaxWorkItems) + ": lower --samples or choose --factors or one --marker");
}

std::unique_ptr<MarkerDetector> detector_for(const std::string &marker, const std::string &texture)
{
  // The texture detector needs the picture the plate shows as its reference.
  if (marker == "texture" && !texture.empty())
    return make_detector(marker, "", {{"reference", texture}});
  return make_detector(marker);
}

}  // namespace

int run_sensitivity(const Arguments &args)
{
  CommandLine cl("sensitivity",
                 "Varies one factor at a time from the nominal view (marker 0.5 m ahead, fronto-parallel, centred,\n"
                 "no degradation), renders SAMPLES jittered views per setting with their exact ground truth and\n"
                 "runs the detector (full-frame mode). Writes DIR/sensitivity.csv\n"
                 "(marker,factor,value,samples,success_rate,median_err_px,p95_err_px,median_ms; success = found\n"
                 "with every point within the tolerance; figures over the samples whose reference points are in\n"
                 "view), DIR/stops_working_at.md (per factor and marker: the first value, walking away from the\n"
                 "nominal, where success < 90 %) and one plot per factor, DIR/<factor>.png, plus DIR/overview.png.\n"
                 "Factors: " + join_list(factor_names()) + ".\n"
                 "--marker and --out are required, except with --list-markers.");
  cl.value("marker", "NAME|all", "marker detector (" + join_list(marker_kind_names()) + ") or all of them", std::nullopt,
           true)
      .flag("list-markers", "print the markers `all` runs, one per line, and exit")
      .value("texture", "IMG", "picture of the texture marker (with all: of the texture marker only)", "", true)
      .value("background", "IMG", "background texture (default: the project's own)", "", true)
      .value("samples", "N", "jittered samples per setting", "5")
      .within({1, 1000, ""})
      .value("factors", "LIST", "comma-separated factors to run (default: all)", std::nullopt, true)
      .value("values", "LIST",
             "values to sweep instead of the built-in ones (one factor only; the same ranges as a synth spec)",
             std::nullopt, true)
      .value("seed", "N", "seed of the jitter and noise", "1")
      .within(valid::seed)
      .value("tolerance", "PX", "largest point error of a success, pixels", "5")
      .within(valid::tolerance_px)
      .value("out", "DIR", "output directory", std::nullopt, true);
  if (!cl.parse(args))
    return 0;
  if (cl.flag_set("list-markers")) {
    for (const std::string &marker : selected_markers("all"))
      std::cout << marker << '\n';
    return 0;
  }
  if (!cl.has("marker") || !cl.has("out"))
    throw UsageError("sensitivity: --marker and --out are required (see vservo sensitivity --help)");
  std::vector<std::string> choices = marker_kind_names();
  choices.push_back("all");
  const std::string choice = cl.choice("marker", choices);
  SensitivityOptions options;
  options.factors = selected_factors(cl);
  options.samples = static_cast<int>(cl.integer("samples"));
  options.seed = static_cast<std::uint64_t>(cl.integer("seed"));
  options.tolerance_px = cl.positive_number("tolerance");
  const std::vector<std::string> markers = selected_markers(choice);
  check_view_count(options.factors, markers.size(), options.samples);
  const std::filesystem::path dir = cl.text("out");
  OutputDirectory out(dir, "vservo sensitivity", sensitivity_output_kinds());

  const vpImage<vpRGBa> background = load_background(cl.text("background"));
  std::size_t settings = 0;
  for (const SensitivityFactor &f : options.factors)
    settings += f.values.size();
  std::vector<SensitivityRow> rows;
  for (const std::string &marker : markers) {
    const bool own_texture = choice != "all" || marker == "texture";
    const std::string texture = own_texture ? cl.text("texture") : "";
    SyntheticScene scene(course_camera(), make_marker_artwork(parse_marker_kind(marker), texture), background);
    const std::unique_ptr<MarkerDetector> detector = detector_for(marker, texture);
    const auto start = std::chrono::steady_clock::now();
    std::size_t done = 0;
    ProgressLine progress("sensitivity: " + marker, settings, "settings");
    const std::vector<SensitivityRow> marker_rows =
        run_sensitivity(scene, *detector, marker, options, [&](const SensitivityRow &) { progress.update(++done); });
    rows.insert(rows.end(), marker_rows.begin(), marker_rows.end());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "sensitivity: %s: %zu settings in %.1f s\n", marker.c_str(), settings, s);
  }

  AtomicTextFile csv(out.file("sensitivity.csv"));
  write_sensitivity_csv(csv.stream(), rows);
  csv.commit();
  AtomicTextFile table(out.file("stops_working_at.md"));
  write_stops_working_markdown(table.stream(), options.factors, markers, rows);
  table.commit();
  run_plot_script("plot_sensitivity.py", {out.file("sensitivity.csv").string(), out.staging().string()});
  out.commit();
  std::cout << "wrote " << (dir / "sensitivity.csv").string() << ", " << (dir / "stops_working_at.md").string()
            << " and plots in " << dir.string() << '\n';
  return 0;
}

}  // namespace vservo::cli
