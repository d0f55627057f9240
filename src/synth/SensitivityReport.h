// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The sensitivity study's outputs: sensitivity.csv and the "stops working at" table.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <vservo/synth/SensitivitySweep.h>
#include <vservo/io/CsvColumns.h>
#include <vservo/io/OutputFiles.h>

namespace vservo {

/// marker,factor,value,samples,success_rate,median_err_px,p95_err_px,median_ms: the columns
/// of sensitivity.csv, and its header line.
CsvColumns sensitivity_columns();
std::string sensitivity_header();

/// The header and one line per row; undefined figures (nothing found, nothing in view) are empty cells.
void write_sensitivity_csv(std::ostream &out, const std::vector<SensitivityRow> &rows);

/// Where a marker stops working along one factor: walking away from the nominal value in
/// each direction, the first value whose success rate is below the threshold (settings
/// with no sample in view are passed over).
struct StopsWorkingAt {
  bool fails_at_nominal = false;
  std::optional<double> below;  ///< on the side of values smaller than the nominal
  std::optional<double> above;  ///< on the side of larger values
  bool has_below = false;       ///< the sweep has values on that side
  bool has_above = false;
};

StopsWorkingAt stops_working_at(const SensitivityFactor &factor, const std::vector<SensitivityRow> &rows,
                                const std::string &marker, double threshold = 0.9);

/// A Markdown table: one row per factor (its range and nominal), one column per marker; a
/// cell gives the value(s) where success first drops below the threshold, "—" when it never
/// does over the range swept.
void write_stops_working_markdown(std::ostream &out, const std::vector<SensitivityFactor> &factors,
                                  const std::vector<std::string> &markers, const std::vector<SensitivityRow> &rows,
                                  double threshold = 0.9);

/// The files `vservo sensitivity` writes into its output directory: sensitivity.csv,
/// stops_working_at.md and the plots of tools/plot_sensitivity.py (*.png).
std::vector<OutputKind> sensitivity_output_kinds();

}  // namespace vservo
