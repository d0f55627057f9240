// SPDX-License-Identifier: GPL-2.0-or-later
#include <algorithm>
#include <cctype>
#include <vservo/eval/DetectionCsv.h>

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <vservo/core/NumberFormat.h>
#include <vservo/core/TextInput.h>
#include <vservo/io/CsvCells.h>

namespace vservo {

namespace {

// The centre and the four points, in the ground-truth order (docs/ground_truth.md).
void add_marker_point_columns(CsvColumns &columns, const std::string &prefix, const std::string &how)
{
  add_pixel_columns(columns, prefix + "c", "the marker's centre" + how);
  for (int k = 1; k <= 4; ++k)
    add_pixel_columns(columns, prefix + "p" + std::to_string(k), "reference point " + std::to_string(k) + how);
}

}  // namespace

CsvColumns detection_columns()
{
  CsvColumns columns{{"frame", "", "the frame: its file name, `<video>#<index>` for a video's, `camera<N>#<index>` for "
                                   "a camera's"},
                     {"found", "", "1 found, 0 not found, unreadable when the frame could not be read"},
                     {"ms", "ms", "the detector's wall time on the frame (empty when unreadable)"}};
  add_marker_point_columns(columns, "", " (empty when not found)");
  return columns;
}

CsvColumns undistorted_columns()
{
  CsvColumns columns;
  add_marker_point_columns(columns, "ud_", ", lens distortion removed (--calibration)");
  return columns;
}

CsvColumns status_columns()
{
  return {{"inside", "", "a found frame's mask of the points p1..p4 that lie in the image, such as 1101 (points "
                         "outside come from the marker's fitted model)"},
          {"reason", "", "why a frame was not found: no-candidate, image-type, model-residual, appearance or "
                         "out-of-view"}};
}

std::string detection_header() { return csv_header(detection_columns()); }

std::string undistorted_header() { return csv_header(undistorted_columns()); }

std::string detection_csv_header(bool undistorted)
{
  return detection_header() + (undistorted ? "," + undistorted_header() : std::string()) + "," +
         csv_header(status_columns());
}

CsvColumns per_frame_columns()
{
  CsvColumns columns{{"frame", "", "the frame, as in both files"},
                     {"visible", "", "the ground truth's visible (1 or 0)"},
                     {"trusted", "", "the ground truth's trusted (1 or 0)"},
                     {"found", "", "the detections' found (1, 0 or unreadable)"}};
  add_numbered_columns(columns, "e", 4, "px", "distance of detected point",
                       " to its ground-truth point (found frames with geometry)");
  columns.insert(columns.end(),
                 {{"max_error", "px", "the largest of e1..e4"},
                  {"success", "", "1 when trusted, found and every point within --tolerance, else 0"},
                  {"ms", "ms", "the detector's wall time on the frame"}});
  return columns;
}

CsvColumns evaluation_summary_columns()
{
  return {{"frames", "", "frames in both files"},
          {"visible", "", "of them, frames with visible = 1"},
          {"trusted", "", "frames with trusted = 1"},
          {"success", "", "trusted frames found with every point within --tolerance"},
          {"success_rate", "fraction", "success / trusted"},
          {"trusted_found", "", "trusted frames the detector found"},
          {"visible0_found", "", "visible = 0 frames the detector found (no success, no false positive)"},
          {"visible0_not_found", "", "visible = 0 frames the detector did not find"},
          {"unreadable", "", "frames the detector could not read"},
          {"median_err_px", "px", "median point error over every point of the trusted frames found (empty when none)"},
          {"p95_err_px", "px", "95th percentile of the same"},
          {"max_err_px", "px", "largest of the same"},
          {"mean_ms", "ms", "mean detector time per frame (empty when no time)"},
          {"std_ms", "ms", "standard deviation of the same"},
          {"median_ms", "ms", "median of the same"},
          {"visible0_within_tolerance", "", "visible = 0 frames found with every point within --tolerance of the "
                                            "ground truth (the points the model extrapolates out of view)"}};
}

namespace {

constexpr std::size_t kColumns = 13;  // detection_columns()
constexpr std::size_t kStatusColumns = 2;  // status_columns()

bool has_status_columns(const std::string &header)
{
  const std::string tail = "," + csv_header(status_columns());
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
    // Every digit that identifies the value: what reads the file gets the detector's own points.
    out << ',' << shortest_number(r.center.x) << ',' << shortest_number(r.center.y);
    for (const cv::Point2d &p : r.points)
      out << ',' << shortest_number(p.x) << ',' << shortest_number(p.y);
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

/// The file's first non-blank line when it is one of the headers load_detections accepts, else
/// detection_header().
std::string header_of(const std::filesystem::path &path)
{
  const std::string extended = std::string(detection_header()) + "," + undistorted_header();
  const std::string accepted[] = {extended, detection_csv_header(false), detection_csv_header(true)};
  // Standard input cannot be read twice: a file from it has the plain header.
  if (is_standard_stream(path))
    return detection_header();
  // Read through read_text_input: a FIFO or a device is refused before anything opens it.
  std::istringstream in(read_text_input(path, "detections"));
  std::string line;
  // Plain text comparison: a malformed first line is left to csv::read_table, which names the
  // file and line.
  while (std::getline(in, line)) {
    if (line.rfind("\xEF\xBB\xBF", 0) == 0)
      line.erase(0, 3);
    line.erase(std::remove_if(line.begin(), line.end(), [](unsigned char c) { return std::isspace(c); }), line.end());
    if (!line.empty())
      return std::find(std::begin(accepted), std::end(accepted), line) != std::end(accepted) ? line
                                                                                             : detection_header();
  }
  return detection_header();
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
  out << csv_header(per_frame_columns()) << '\n';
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
  out << csv_header(evaluation_summary_columns()) << '\n';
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
  out << ',' << s.invisible_within_tolerance << '\n';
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
