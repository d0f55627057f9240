// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Ground-truth CSV files of marker sequences (format: docs/ground_truth.md).
// The real sequences' files and the synthetic generator's are read and written by these
// functions only, so both follow one format.

#include <array>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <vservo/io/CsvColumns.h>

namespace vservo {

/// The columns (docs/ground_truth.md), and the exact header line they make.
CsvColumns ground_truth_columns();
std::string ground_truth_header();

struct GroundTruthGeometry {
  cv::Matx33d artwork_to_image;
  cv::Point2d center;
  std::array<cv::Point2d, 4> points;  ///< p1..p4
};

struct GroundTruthFrame {
  std::string frame;  ///< file name without directory
  bool visible = false;
  bool trusted = false;
  std::optional<double> ecc;
  /// nullopt when the row's geometry cells are empty: "not established".
  std::optional<GroundTruthGeometry> geometry;
};

/// Reads a ground-truth CSV strictly: the exact header, 23 cells per row, 0/1 flags, numbers
/// where numbers belong, geometry cells all filled or all empty, trusted only with geometry
/// and visible, no frame twice. Accepts CRLF line ends, blanks around cells and blank lines.
/// Throws std::runtime_error "file:line: what was expected".
std::vector<GroundTruthFrame> load_ground_truth(const std::filesystem::path &path);

/// Writes the header and one row per frame in the format load_ground_truth reads.
void write_ground_truth(std::ostream &out, const std::vector<GroundTruthFrame> &frames);

}  // namespace vservo
