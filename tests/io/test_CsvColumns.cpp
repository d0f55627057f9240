// SPDX-License-Identifier: GPL-2.0-or-later
// Declared CSV columns: the header is their names in order, the Markdown table one row each.
#include <vservo/io/CsvColumns.h>

#include <sstream>

#include <gtest/gtest.h>

namespace vservo {
namespace {

TEST(CsvColumns, TheHeaderAndTheTableComeFromOneDeclaration)
{
  CsvColumns columns{{"frame", "", "the frame"}};
  add_pixel_columns(columns, "c", "the centre");
  add_numbered_columns(columns, "q", 2, "rad", "angle of joint", ", after the move");
  EXPECT_EQ(csv_header(columns), "frame,cx,cy,q1,q2");
  std::ostringstream table;
  write_markdown_columns(table, columns);
  EXPECT_EQ(table.str(),
            "| column | unit | meaning |\n|---|---|---|\n"
            "| `frame` | — | the frame |\n"
            "| `cx` | px | x of the centre |\n"
            "| `cy` | px | y of the centre |\n"
            "| `q1` | rad | angle of joint 1, after the move |\n"
            "| `q2` | rad | angle of joint 2, after the move |\n");
}

}  // namespace
}  // namespace vservo
