// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Cell-level helpers shared by the CSV writers and the strict CSV readers (ground truth,
// detections): RFC 4180 cells, quoted when needed, read back the same way.

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <vservo/core/ValidRange.h>

namespace vservo::csv {

/// The line without leading/trailing blanks and CR.
std::string trimmed(const std::string &text);

/// `text` as one RFC 4180 cell: in double quotes (inner quotes doubled) when it holds a comma,
/// a quote, a line break or leading/trailing blanks, else as it is.
std::string cell(const std::string &text);

/// `value` as the stream's settings write it when finite; nothing (an empty cell) for an
/// undefined value, never "nan" or "inf".
void write_number(std::ostream &out, double value);

/// The cells of one record: unquoted cells trimmed, quoted cells exactly as written; "a,,"
/// gives three cells. Throws std::invalid_argument for a quote left open or text after a
/// closing quote.
std::vector<std::string> split_cells(const std::string &record);

/// A whole cell as a finite decimal number (features/DecimalNumber.h); nullopt for anything
/// else ("1.5x", "0x10", "nan", "").
std::optional<double> finite_number(const std::string &cell);

/// The cell in column `column` as a number within `range`; throws "file:line: column 'c': ...".
double number_in(const std::string &cell, const std::string &column, const ValidRange &range,
                 const std::filesystem::path &path, std::size_t line);

/// Reads a CSV table with exactly the header `header`, calling `row(cells, line)` for every
/// non-blank record after it (a quoted cell may span lines; `line` is where the record
/// starts). The first cell names a frame: a name seen twice is an error. `what` names the
/// file's role ("ground truth"). Throws std::runtime_error "file:line: ...".
void read_table(const std::filesystem::path &path, const std::string &what, const std::string &header,
                const std::function<void(const std::vector<std::string> &cells, std::size_t line)> &row);

/// Throws std::runtime_error "file:line: what".
[[noreturn]] void fail(const std::filesystem::path &path, std::size_t line, const std::string &what);

}  // namespace vservo::csv
