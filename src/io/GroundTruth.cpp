// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/GroundTruth.h>

#include <iomanip>
#include <stdexcept>

#include <vservo/core/TextInput.h>
#include <vservo/io/CsvCells.h>

namespace vservo {

CsvColumns ground_truth_columns()
{
  CsvColumns columns{{"frame", "", "the image's file name without its folder (`<video>#<index>` for a video's frames)"},
                     {"visible", "", "1 when every reference point lies inside the image, else 0"},
                     {"trusted", "", "1 when the geometry is reliable enough to score point errors against"},
                     {"ecc", "", "how well the ground truth was established (e.g. an alignment's correlation); may "
                                 "be empty; not used for scoring"}};
  for (int row = 1; row <= 3; ++row)
    for (int column = 1; column <= 3; ++column)
      columns.push_back({"h" + std::to_string(row) + std::to_string(column), "",
                         "entry (" + std::to_string(row) + ", " + std::to_string(column) +
                             ") of the homography from artwork coordinates to image pixels (h33 = 1)"});
  add_pixel_columns(columns, "c", "the marker's centre (the homography applied to the artwork centre)");
  for (int k = 1; k <= 4; ++k)
    add_pixel_columns(columns, "p" + std::to_string(k), "reference point " + std::to_string(k));
  return columns;
}

std::string ground_truth_header() { return csv_header(ground_truth_columns()); }

namespace {

constexpr std::size_t kColumns = 23;
constexpr std::size_t kFirstGeometryColumn = 4;

std::vector<std::string> header_names() { return csv::split_cells(ground_truth_header()); }

class RowParser {
public:
  RowParser(const std::filesystem::path &path, std::size_t line) : path_(path), line_(line) {}

  [[noreturn]] void fail(const std::string &what) const { csv::fail(path_, line_, what); }

  bool flag(const std::string &cell, const std::string &column) const
  {
    if (cell == "0" || cell == "1")
      return cell == "1";
    fail("column '" + column + "' must be 0 or 1, got " + quoted_excerpt(cell));
  }

  double number(const std::string &cell, const std::string &column, const ValidRange &range) const
  {
    return csv::number_in(cell, column, range, path_, line_);
  }

private:
  const std::filesystem::path &path_;
  std::size_t line_;
};

GroundTruthFrame parse_row(const std::vector<std::string> &cells, const RowParser &parser)
{
  const std::vector<std::string> names = header_names();
  if (cells.size() != kColumns)
    parser.fail("expected " + std::to_string(kColumns) + " comma-separated cells (" + ground_truth_header() + "), got " +
                std::to_string(cells.size()));
  GroundTruthFrame row;
  row.frame = cells[0];
  if (row.frame.empty())
    parser.fail("column 'frame' is empty; expected the frame's file name");
  row.visible = parser.flag(cells[1], names[1]);
  row.trusted = parser.flag(cells[2], names[2]);
  if (!cells[3].empty())
    row.ecc = parser.number(cells[3], names[3], valid::alignment_ecc);

  std::size_t empty = 0;
  for (std::size_t k = kFirstGeometryColumn; k < kColumns; ++k)
    empty += cells[k].empty() ? 1 : 0;
  if (empty != 0 && empty != kColumns - kFirstGeometryColumn)
    parser.fail("geometry cells h11..p4y must be all filled or all empty (not established), got " +
                std::to_string(empty) + " empty of " + std::to_string(kColumns - kFirstGeometryColumn));
  if (empty == 0) {
    double v[kColumns];
    // h11..h33, then the points cx..p4y.
    for (std::size_t k = kFirstGeometryColumn; k < kColumns; ++k)
      v[k] = parser.number(cells[k], names[k], k < 13 ? valid::homography_entry : valid::pixel_coordinate_px);
    GroundTruthGeometry g;
    g.artwork_to_image = cv::Matx33d(v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12]);
    g.center = cv::Point2d(v[13], v[14]);
    for (int p = 0; p < 4; ++p)
      g.points[p] = cv::Point2d(v[15 + 2 * p], v[16 + 2 * p]);
    row.geometry = g;
  }
  if (row.trusted && (!row.visible || !row.geometry))
    parser.fail("trusted=1 requires visible=1 and the geometry cells");
  return row;
}

}  // namespace

std::vector<GroundTruthFrame> load_ground_truth(const std::filesystem::path &path)
{
  std::vector<GroundTruthFrame> frames;
  csv::read_table(path, "ground truth", ground_truth_header(), [&](const std::vector<std::string> &cells, std::size_t line) {
    frames.push_back(parse_row(cells, RowParser(path, line)));
  });
  return frames;
}

void write_ground_truth(std::ostream &out, const std::vector<GroundTruthFrame> &frames)
{
  out << ground_truth_header() << '\n';
  for (const GroundTruthFrame &f : frames) {
    out << csv::cell(f.frame) << ',' << (f.visible ? 1 : 0) << ',' << (f.trusted ? 1 : 0) << ',';
    if (f.ecc)
      out << std::setprecision(6) << *f.ecc;
    if (f.geometry) {
      const GroundTruthGeometry &g = *f.geometry;
      out << std::setprecision(10);
      for (int k = 0; k < 9; ++k)
        out << ',' << g.artwork_to_image(k / 3, k % 3);
      out << std::fixed << std::setprecision(3) << ',' << g.center.x << ',' << g.center.y;
      for (const cv::Point2d &p : g.points)
        out << ',' << p.x << ',' << p.y;
      out.unsetf(std::ios::floatfield);
    } else {
      out << std::string(kColumns - kFirstGeometryColumn, ',');
    }
    out << '\n';
  }
}

}  // namespace vservo
