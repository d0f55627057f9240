// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/CsvReference.h"

#include <vservo/eval/DetectionCsv.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/loop/LogColumns.h>
#include <vservo/synth/SensitivityReport.h>
#include <vservo/synth/SequenceLog.h>

namespace vservo::cli {

std::vector<CsvFileColumns> csv_files()
{
  return {{"detect", "FILE.csv (--out)", detection_columns()},
          {"detect --calibration", "FILE.csv, after p4y", undistorted_columns()},
          {"detect", "FILE.csv, the last columns", status_columns()},
          {"eval", "DIR/per_frame.csv", per_frame_columns()},
          {"eval", "DIR/summary.csv", evaluation_summary_columns()},
          {"track", "DIR/steps.csv", tracking_step_columns()},
          {"track", "DIR/summary.csv", tracking_summary_columns()},
          {"track, servo", "DIR/targets.csv", target_columns()},
          {"sweep", "DIR/sweep.csv", sweep_columns()},
          {"servo", "DIR/steps.csv", servo_step_columns()},
          {"servo", "DIR/summary.csv", servo_summary_columns()},
          {"servo", "DIR/limits.csv", servo_limits_columns()},
          {"servo", "DIR/joint_limits.csv", joint_limit_columns()},
          {"servo", "DIR/servo_points.csv", servo_point_columns()},
          {"synth", "DIR/ground_truth.csv (eval --gt reads it too)", ground_truth_columns()},
          {"synth", "DIR/conditions.csv", conditions_columns()},
          {"sensitivity", "DIR/sensitivity.csv", sensitivity_columns()}};
}

void write_csv_reference(std::ostream &out)
{
  bool first = true;
  for (const CsvFileColumns &file : csv_files()) {
    out << (first ? "" : "\n") << "#### " << file.commands << ": " << file.file << "\n\n"
        << "`" << csv_header(file.columns) << "`\n\n";
    write_markdown_columns(out, file.columns);
    first = false;
  }
}

}  // namespace vservo::cli
