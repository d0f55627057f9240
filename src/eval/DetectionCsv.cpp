#include <algorithm>
#include <cctype>
#include <vservo/eval/DetectionCsv.h>

#include <fstream>
#include <iomanip>
#include <stdexcept>

#include <vservo/core/TextInput.h>
#include <vservo/io/CsvCells.h>

namespace vservo {

const char *const kDetectionHeader = "frame,found,ms,cx,cy,p1x,p1y,p2x,p2y,p3x,p3y,p4x,p4y";
const char *const kUndistortedHeader = "ud_cx,ud_cy,ud_p1x,ud_p1y,ud_p2x,ud_p2y,ud_p3x,ud_p3y,ud_p4x,ud_p4y";
const char *const kDetectionStatusHeader = "inside,reason";

std::string detection_csv_header(bool undistorted)
{
  return std::string(kDetectionHeader) + (undistorted ? std::string(",") + kUndistortedHeader : "") + "," +
         kDetectionStatusHeader;
}

namespace {

constexpr std::size_t kColumns = 13;
constexpr std::size_t kStatusColumns = 2;

bool has_status_columns(const std::string &header)
{
  const std::string tail = std::string(",") + kDetectionStatusHeader;
  return header.size() > tail.size() && header.compare(header.size() - tail.size(), tail.size(), tail) == 0;
}

bool is_inside_mask(const std::string &text)
{
  return text.size() == 4 && text.find_first_not_of("01") == std::string::npos;
}

/// The inside and reason cells of a row whose status is already read.
void parse_status_cells(const std::string &inside, const std::string &reason, DetectionRecord &r,
                        const std::filesystem::path &path, std::size_t line)
{
  if (r.status == DetectionStatus::found) {
    if (!is_inside_mask(inside))
      csv::fail(path, line, "column 'inside' of a found row must be four 0/1 characters such as 1101, got " +
                                quoted_excerpt(inside));
    if (!reason.empty())
      csv::fail(path, line, "column 'reason' must be empty when found is 1, got " + quoted_excerpt(reason));
    r.inside = inside;
    return;
  }
  if (!inside.empty())
    csv::fail(path, line, "column 'inside' must be empty when nothing was found, got " + quoted_excerpt(inside));
  r.reason = reason;
}

const char *status_cell(DetectionStatus status)
{
  switch (status) {
  case DetectionStatus::found:
    return "1";
  case DetectionStatus::not_found:
    return "0";
  case DetectionStatus::unreadable:
    return "unreadable";
  }
  return "0";
}

DetectionRecord parse_row(const std::vector<std::string> &cells, const std::string &header,
                          const std::filesystem::path &path, std::size_t line)
{
  const std::vector<std::string> names = csv::split_cells(header);
  if (cells.size() != names.size())
    csv::fail(path, line,
              "expected " + std::to_string(names.size()) + " comma-separated cells (" + header + "), got " +
                  std::to_string(cells.size()));
  DetectionRecord r;
  r.frame = cells[0];
  if (r.frame.empty())
    csv::fail(path, line, "column 'frame' is empty; expected the frame's file name");
  if (cells[1] == "1")
    r.status = DetectionStatus::found;
  else if (cells[1] == "0")
    r.status = DetectionStatus::not_found;
  else if (cells[1] == "unreadable")
    r.status = DetectionStatus::unreadable;
  else
    csv::fail(path, line, "column 'found' must be 1, 0 or unreadable, got " + quoted_excerpt(cells[1]));

  if (r.status != DetectionStatus::unreadable)
    r.ms = csv::number_in(cells[2], "ms", valid::runtime_ms, path, line);
  else if (!cells[2].empty())
    csv::fail(path, line, "an unreadable frame has an empty 'ms' cell, got " + quoted_excerpt(cells[2]));
  const std::size_t point_columns = names.size() - (has_status_columns(header) ? kStatusColumns : 0);
  for (std::size_t k = 3; k < point_columns; ++k) {
    if (r.status != DetectionStatus::found) {
      if (!cells[k].empty())
        csv::fail(path, line, "column '" + names[k] + "' must be empty when found is " + cells[1]);
      continue;
    }
    const double v = csv::number_in(cells[k], names[k], valid::pixel_coordinate_px, path, line);
    if (k >= kColumns)
      continue;  // an undistorted cell: checked, not kept
    const std::size_t point = (k - 3) / 2, axis = (k - 3) % 2;
    cv::Point2d &target = point == 0 ? r.center : r.points[point - 1];
    (axis == 0 ? target.x : target.y) = v;
  }
  if (point_columns < names.size())
    parse_status_cells(cells[point_columns], cells[point_columns + 1], r, path, line);
  return r;
}

/// ",cx,cy,p1x,...,p4y" of a found record, ten empty cells otherwise.
void write_point_cells(std::ostream &out, const DetectionRecord &r)
{
  if (r.status == DetectionStatus::found) {
    out << std::fixed << std::setprecision(4) << ',' << r.center.x << ',' << r.center.y;
    for (const cv::Point2d &p : r.points)
      out << ',' << p.x << ',' << p.y;
  } else {
    out << std::string(kColumns - 3, ',');
  }
}

/// ",inside,reason".
void write_status_cells(std::ostream &out, const DetectionRecord &r)
{
  out << ',' << (r.status == DetectionStatus::found ? r.inside : std::string()) << ','
      << (r.status == DetectionStatus::not_found ? csv::cell(r.reason) : std::string());
}

void write_frame_cells(std::ostream &out, const DetectionRecord &r)
{
  out << csv::cell(r.frame) << ',' << status_cell(r.status) << ',';
  if (r.ms)
    out << std::fixed << std::setprecision(4) << *r.ms;
}

/// The file's first non-blank line when it is one of the headers load_detections accepts,
/// else kDetectionHeader.
std::string header_of(const std::filesystem::path &path)
{
  const std::string extended = std::string(kDetectionHeader) + "," + kUndistortedHeader;
  const std::string accepted[] = {extended, detection_csv_header(false), detection_csv_header(true)};
  std::ifstream in(path);
  std::string line;
  // Plain text comparison: a malformed first line is left to csv::read_table, which names the
  // file and line.
  while (std::getline(in, line)) {
    if (line.rfind("\xEF\xBB\xBF", 0) == 0)
      line.erase(0, 3);
    line.erase(std::remove_if(line.begin(), line.end(), [](unsigned char c) { return std::isspace(c); }), line.end());
    if (!line.empty())
      return std::find(std::begin(accepted), std::end(accepted), line) != std::end(accepted) ? line
                                                                                             : kDetectionHeader;
  }
  return kDetectionHeader;
}

}  // namespace

void write_detection_row(std::ostream &out, const DetectionRecord &r)
{
  write_frame_cells(out, r);
  write_point_cells(out, r);
  write_status_cells(out, r);
  out.unsetf(std::ios::floatfield);
  out << '\n';
}

void write_detection_row(std::ostream &out, const DetectionRecord &r, const DetectionRecord &undistorted)
{
  write_frame_cells(out, r);
  write_point_cells(out, r);
  write_point_cells(out, undistorted);
  write_status_cells(out, r);
  out.unsetf(std::ios::floatfield);
  out << '\n';
}

std::vector<DetectionRecord> load_detections(const std::filesystem::path &path)
{
  std::vector<DetectionRecord> records;
  const std::string header = header_of(path);
  csv::read_table(path, "detections", header, [&](const std::vector<std::string> &cells, std::size_t line) {
    records.push_back(parse_row(cells, header, path, line));
  });
  return records;
}

void write_per_frame_csv(std::ostream &out, const std::vector<FrameEvaluation> &frames)
{
  out << "frame,visible,trusted,found,e1,e2,e3,e4,max_error,success,ms\n";
  for (const FrameEvaluation &f : frames) {
    out << csv::cell(f.frame) << ',' << (f.visible ? 1 : 0) << ',' << (f.trusted ? 1 : 0) << ',' << status_cell(f.status);
    out << std::fixed << std::setprecision(4);
    if (f.errors) {
      double worst = 0.0;
      for (const double e : *f.errors) {
        out << ',' << e;
        worst = std::max(worst, e);
      }
      out << ',' << worst;
    } else {
      out << ",,,,,";
    }
    out << ',' << (f.success ? 1 : 0) << ',';
    if (f.ms)
      out << *f.ms;
    out.unsetf(std::ios::floatfield);
    out << '\n';
  }
}

void write_summary_csv(std::ostream &out, const EvaluationSummary &s)
{
  out << "frames,visible,trusted,success,success_rate,trusted_found,visible0_found,visible0_not_found,unreadable,"
         "median_err_px,p95_err_px,max_err_px,mean_ms,std_ms,median_ms,visible0_within_tolerance\n";
  out << s.frames << ',' << s.visible << ',' << s.trusted << ',' << s.successes << ',';
  out << std::fixed << std::setprecision(4) << s.success_rate() << ',';
  out << s.trusted_found << ',' << s.invisible_found << ',' << s.invisible_not_found << ',' << s.unreadable;
  if (s.point_error.count > 0)
    out << ',' << s.point_error.median << ',' << s.point_error.p95 << ',' << s.point_error.max;
  else
    out << ",,,";
  if (s.runtime.count > 0)
    out << ',' << s.runtime.mean << ',' << s.runtime.std << ',' << s.runtime.median;
  else
    out << ",,,";
  out.unsetf(std::ios::floatfield);
  out << ',' << s.invisible_within_tolerance;
  out << '\n';
}

OutputKind detections_output_kind() { return csv_kind("*.csv", "frame,found,ms"); }

std::vector<OutputKind> eval_output_kinds()
{
  return {{"summary.txt", text_starting("detections: "), "a text starting 'detections: '"},
          csv_kind("summary.csv", "frames,visible,trusted,success"),
          csv_kind("per_frame.csv", "frame,visible,trusted,found"), image_kind("errors.png"),
          image_kind("runtime.png")};
}

}  // namespace vservo
