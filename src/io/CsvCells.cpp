// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/CsvCells.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include <vservo/core/DecimalNumber.h>
#include <vservo/core/TextInput.h>

namespace vservo::csv {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// The next record of `in` (its physical lines joined with '\n' while a quote is open);
/// false at the end. `lines` counts the physical lines read.
bool next_record(std::istream &in, std::string &record, std::size_t &lines)
{
  record.clear();
  std::string line;
  bool open_quote = false;
  bool any = false;
  while (std::getline(in, line)) {
    ++lines;
    any = true;
    if (open_quote)
      record += '\n';
    record += line;
    for (const char c : line)
      open_quote = c == '"' ? !open_quote : open_quote;
    if (!open_quote)
      return true;
  }
  return any;
}

}  // namespace

std::string trimmed(const std::string &text)
{
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos)
    return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::string cell(const std::string &text)
{
  const bool needs_quotes = text.find_first_of(",\"\r\n") != std::string::npos ||
                            (!text.empty() && (blank(text.front()) || blank(text.back())));
  if (!needs_quotes)
    return text;
  std::string quoted = "\"";
  for (const char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void write_number(std::ostream &out, double value)
{
  if (std::isfinite(value))
    out << value;
}

std::vector<std::string> split_cells(const std::string &record)
{
  std::vector<std::string> cells;
  std::size_t at = 0;
  while (true) {
    while (at < record.size() && blank(record[at]))
      ++at;
    std::string value;
    if (at < record.size() && record[at] == '"') {
      ++at;
      while (true) {
        if (at >= record.size())
          throw std::invalid_argument("a quoted cell is not closed (\" missing)");
        if (record[at] == '"') {
          if (at + 1 < record.size() && record[at + 1] == '"') {
            value += '"';
            at += 2;
            continue;
          }
          ++at;
          break;
        }
        value += record[at++];
      }
      while (at < record.size() && blank(record[at]))
        ++at;
      if (at < record.size() && record[at] != ',')
        throw std::invalid_argument("text after the closing quote of cell " + std::to_string(cells.size() + 1));
    } else {
      const std::size_t end = record.find(',', at);
      value = trimmed(record.substr(at, end == std::string::npos ? std::string::npos : end - at));
      if (value.find('"') != std::string::npos)
        throw std::invalid_argument("cell " + std::to_string(cells.size() + 1) +
                                    " holds a quote but is not quoted (write \"\" inside a quoted cell)");
      at = end == std::string::npos ? record.size() : end;
    }
    cells.push_back(value);
    if (at >= record.size())
      return cells;
    ++at;  // the comma
  }
}

std::optional<double> finite_number(const std::string &cell) { return parse_decimal(cell).value; }

double number_in(const std::string &cell, const std::string &column, const ValidRange &range,
                 const std::filesystem::path &path, std::size_t line)
{
  const DecimalNumber number = parse_decimal(cell);
  if (!number.value)
    fail(path, line, "column '" + column + "': " + number.problem);
  if (!range.contains(*number.value))
    fail(path, line, "column '" + column + "' must be in " + range.text() + ", got " + quoted_excerpt(cell));
  return *number.value;
}

void read_table(const std::filesystem::path &path, const std::string &what, const std::string &header,
                const std::function<void(const std::vector<std::string> &cells, std::size_t line)> &row)
{
  std::istringstream in(read_text_input(path, what));
  const std::vector<std::string> header_cells = split_cells(header);
  std::set<std::string> frames;
  std::string record;
  std::size_t lines = 0;
  bool header_seen = false;
  while (true) {
    const std::size_t first_line = lines + 1;
    if (!next_record(in, record, lines))
      break;
    if (trimmed(record).empty())
      continue;
    std::vector<std::string> cells;
    try {
      cells = split_cells(record);
    } catch (const std::invalid_argument &e) {
      fail(path, first_line, e.what());
    }
    if (!header_seen) {
      if (cells != header_cells)
        fail(path, first_line, "expected the header line " + header + ", got " + quoted_excerpt(trimmed(record), 60));
      header_seen = true;
      continue;
    }
    if (!cells.empty() && !cells[0].empty() && !frames.insert(cells[0]).second)
      fail(path, first_line, "frame " + quoted_excerpt(cells[0], 200) + " appears twice");
    row(cells, first_line);
  }
  if (!header_seen)
    fail(path, 1, "empty file; expected the header line " + header);
}

void fail(const std::filesystem::path &path, std::size_t line, const std::string &what)
{
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + what);
}

}  // namespace vservo::csv
