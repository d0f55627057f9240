// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Every CSV file the commands write, with its columns as the writers declare them: what
// `vservo --csv-columns` prints, docs/cli.md's generated tables.

#include <ostream>
#include <string>
#include <vector>

#include <vservo/io/CsvColumns.h>

namespace vservo::cli {

struct CsvFileColumns {
  std::string commands;  ///< the commands writing it: "servo", "servo, track"
  std::string file;      ///< "DIR/steps.csv", "FILE.csv (--out)"
  CsvColumns columns;
};

/// Every CSV file of every command, each with the columns its writer writes.
std::vector<CsvFileColumns> csv_files();

/// csv_files() as Markdown: a heading and a column | unit | meaning table per file.
void write_csv_reference(std::ostream &out);

}  // namespace vservo::cli
