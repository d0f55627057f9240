#pragma once
// Cell-level helpers shared by the strict CSV readers (ground truth, detections).

#include <filesystem>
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

/// Throws std::runtime_error "file:line: what".
[[noreturn]] void fail(const std::filesystem::path &path, std::size_t line, const std::string &what);

}  // namespace vservo::csv
