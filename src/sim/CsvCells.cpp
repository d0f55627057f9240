#include "sim/CsvCells.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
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

void fail(const std::filesystem::path &path, std::size_t line, const std::string &what)
{
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + what);
}

}  // namespace vservo::csv
