// SPDX-License-Identifier: GPL-2.0-or-later
// vservo eval: compares a detections CSV with a ground-truth CSV.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "apps/Commands.h"
#include "apps/PlotScripts.h"
#include <vservo/eval/DetectionCsv.h>
#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/io/CommandLine.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/io/OutputFiles.h>

namespace vservo::cli {
namespace {

std::string formatted(const char *format, double value)
{
  if (!std::isfinite(value))
    throw std::runtime_error("a computed figure of the evaluation is not finite; nothing was written");
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string summary_text(const EvaluationSummary &s)
{
  std::ostringstream out;
  out << "frames in both:   " << s.frames << "  (only in detections: " << s.only_in_detections
      << ", only in ground truth: " << s.only_in_ground_truth << ")\n"
      << "visible:          " << s.visible << "\n"
      << "trusted:          " << s.trusted << "\n"
      << "success:          " << s.successes << " / " << s.trusted << " trusted = "
      << formatted("%.1f", 100.0 * s.success_rate()) << " %  (found, every point within "
      << formatted("%g", s.tolerance) << " px)\n"
      << "trusted found:    " << s.trusted_found << "\n"
      << "visible=0 frames: " << s.invisible_found << " found, " << s.invisible_not_found
      << " not found  (neither success nor false positive)\n"
      << "visible=0 scored: " << s.invisible_within_tolerance << " of " << s.invisible_found
      << " found with every point within " << formatted("%g", s.tolerance)
      << " px (points outside the image included)\n"
      << "unreadable:       " << s.unreadable << "\n";
  if (s.point_error.count > 0)
    out << "point error px:   median " << formatted("%.3f", s.point_error.median) << "  p95 "
        << formatted("%.3f", s.point_error.p95) << "  max " << formatted("%.3f", s.point_error.max) << "  ("
        << s.point_error.count << " points of trusted found frames)\n";
  else
    out << "point error px:   none (no trusted frame found)\n";
  if (s.runtime.count > 0)
    out << "runtime ms:       mean " << formatted("%.3f", s.runtime.mean) << "  std " << formatted("%.3f", s.runtime.std)
        << "  median " << formatted("%.3f", s.runtime.median) << "  (" << s.runtime.count << " frames)\n";
  return out.str();
}

}  // namespace

int run_eval(const Arguments &args)
{
  CommandLine cl("eval",
                 "Compares detections (vservo detect --out) with a ground-truth CSV over the frames present in\n"
                 "both. Success: a trusted frame found with every point within the tolerance. Frames with\n"
                 "visible=0 are reported apart, their points scored too. Writes DIR/summary.txt, DIR/summary.csv, DIR/per_frame.csv and\n"
                 "plots of the error and runtime per frame (DIR/errors.png, DIR/runtime.png).");
  cl.value("detections", "FILE.csv", "detections CSV written by vservo detect")
      .standard_input()
      .value("gt", "GT.csv", "ground-truth CSV (its format: docs/ground_truth.md)")
      .standard_input()
      .value("tolerance", "PX", "largest point error of a success, pixels", "5")
      .within(valid::tolerance_px)
      .value("out", "DIR", "output directory", "out/eval");
  if (!cl.parse(args))
    return 0;
  const double tolerance = cl.positive_number("tolerance");
  const std::filesystem::path dir = cl.text("out");
  OutputDirectory out(dir, "vservo eval", eval_output_kinds());

  const Evaluation evaluation =
      evaluate(load_detections(cl.text("detections")), load_ground_truth(cl.text("gt")), tolerance);
  if (evaluation.summary.frames == 0)
    throw std::runtime_error("no frame of " + cl.text("detections") + " appears in " + cl.text("gt") +
                             " (frames are matched by file name)");
  const std::string text = summary_text(evaluation.summary);

  AtomicTextFile summary(out.file("summary.txt"));
  summary.stream() << "detections: " << cl.text("detections") << "\nground truth: " << cl.text("gt") << '\n' << text;
  summary.commit();
  AtomicTextFile summary_csv(out.file("summary.csv"));
  write_summary_csv(summary_csv.stream(), evaluation.summary);
  summary_csv.commit();
  AtomicTextFile per_frame(out.file("per_frame.csv"));
  write_per_frame_csv(per_frame.stream(), evaluation.frames);
  per_frame.commit();
  std::cout << text;
  run_plot_script("plot_eval.py", {out.file("per_frame.csv").string(), out.staging().string(), formatted("%g", tolerance)});
  out.commit();
  std::cerr << "eval: wrote " << (dir / "summary.txt").string() << ", " << (dir / "summary.csv").string() << ", "
            << (dir / "per_frame.csv").string()
            << " and plots in " << dir.string() << '\n';
  return 0;
}

}  // namespace vservo::cli
