// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A CSV file's columns, declared once by the code that writes it: each column's name, unit and
// meaning. The writer writes its header line from the declaration, and `vservo --csv-columns`
// prints the declarations as the tables of docs/cli.md, so that the docs cannot drift from the
// files.

#include <ostream>
#include <string>
#include <vector>

namespace vservo {

struct CsvColumn {
  std::string name;     ///< as in the header
  std::string unit;     ///< "px", "s", "ms", "rad", "m", "fraction", ...; "" for names, counts and flags
  std::string meaning;  ///< one phrase
};

using CsvColumns = std::vector<CsvColumn>;

/// Appends `prefix`x and `prefix`y (unit px): the x and y of `what` in the image.
void add_pixel_columns(CsvColumns &columns, const std::string &prefix, const std::string &what);

/// Appends `prefix`1..`prefix``count` with `unit`, each meaning "`what` N`detail`"
/// (`detail` brings its own leading blank or comma).
void add_numbered_columns(CsvColumns &columns, const std::string &prefix, int count, const std::string &unit,
                          const std::string &what, const std::string &detail);

/// The header line of `columns` (without the newline): their names joined by commas.
std::string csv_header(const CsvColumns &columns);

/// `columns` as a Markdown table "| column | unit | meaning |" (a unit "" shown as "—").
void write_markdown_columns(std::ostream &out, const CsvColumns &columns);

}  // namespace vservo
