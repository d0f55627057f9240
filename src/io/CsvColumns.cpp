// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/CsvColumns.h>

namespace vservo {

void add_pixel_columns(CsvColumns &columns, const std::string &prefix, const std::string &what)
{
  columns.push_back({prefix + "x", "px", "x of " + what});
  columns.push_back({prefix + "y", "px", "y of " + what});
}

void add_numbered_columns(CsvColumns &columns, const std::string &prefix, int count, const std::string &unit,
                          const std::string &what, const std::string &detail)
{
  for (int k = 1; k <= count; ++k)
    columns.push_back({prefix + std::to_string(k), unit, what + " " + std::to_string(k) + detail});
}

std::string csv_header(const CsvColumns &columns)
{
  std::string header;
  for (const CsvColumn &column : columns)
    header += (header.empty() ? "" : ",") + column.name;
  return header;
}

void write_markdown_columns(std::ostream &out, const CsvColumns &columns)
{
  out << "| column | unit | meaning |\n|---|---|---|\n";
  for (const CsvColumn &column : columns)
    out << "| `" << column.name << "` | " << (column.unit.empty() ? "—" : column.unit) << " | " << column.meaning
        << " |\n";
}

}  // namespace vservo
