#include "sim/CsvCells.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace vservo::csv {

std::string trimmed(const std::string &text)
{
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos)
    return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> split_cells(const std::string &line)
{
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ','))
    cells.push_back(trimmed(cell));
  // getline drops the empty cell after a final comma.
  if (!line.empty() && line.back() == ',')
    cells.emplace_back();
  return cells;
}

std::optional<double> finite_number(const std::string &cell)
{
  if (cell.empty())
    return std::nullopt;
  char *end = nullptr;
  errno = 0;
  const double value = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(value))
    return std::nullopt;
  return value;
}

void read_table(const std::filesystem::path &path, const std::string &what, const std::string &header,
                const std::function<void(const std::vector<std::string> &cells, std::size_t line)> &row)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read " + what + " " + path.string());
  const std::vector<std::string> header_cells = split_cells(header);
  std::set<std::string> frames;
  std::string line;
  std::size_t number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trimmed(line);
    if (text.empty())
      continue;
    const std::vector<std::string> cells = split_cells(text);
    if (!header_seen) {
      if (cells != header_cells)
        fail(path, number, "expected the header line " + header);
      header_seen = true;
      continue;
    }
    if (!cells.empty() && !cells[0].empty() && !frames.insert(cells[0]).second)
      fail(path, number, "frame '" + cells[0] + "' appears twice");
    row(cells, number);
  }
  if (in.bad())
    throw std::runtime_error("read error on " + what + " " + path.string());
  if (!header_seen)
    fail(path, 1, "empty file; expected the header line " + header);
}

void fail(const std::filesystem::path &path, std::size_t line, const std::string &what)
{
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + what);
}

}  // namespace vservo::csv
