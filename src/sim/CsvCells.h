#pragma once
// Cell-level helpers shared by the strict CSV readers (ground truth, detections).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vservo::csv {

/// The line without leading/trailing blanks and CR.
std::string trimmed(const std::string &text);

/// Comma-separated cells, each trimmed; "a,," gives three cells.
std::vector<std::string> split_cells(const std::string &line);

/// A whole cell as a finite double; nullopt for anything else ("1.5x", "nan", "").
std::optional<double> finite_number(const std::string &cell);

/// Reads a CSV table with exactly the header `header`, calling `row(cells, line)` for every
/// non-blank line after it. The first cell names a frame: a name seen twice is an error.
/// `what` names the file's role ("ground truth"). Throws std::runtime_error "file:line: ...".
void read_table(const std::filesystem::path &path, const std::string &what, const std::string &header,
                const std::function<void(const std::vector<std::string> &cells, std::size_t line)> &row);

/// Throws std::runtime_error "file:line: what".
[[noreturn]] void fail(const std::filesystem::path &path, std::size_t line, const std::string &what);

}  // namespace vservo::csv
