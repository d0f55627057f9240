// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The detections CSV: frame,found,ms,cx,cy,p1x,p1y,p2x,p2y,p3x,p3y,p4x,p4y. `found` is 1, 0 or
// `unreadable`; the other cells are empty when nothing was found. With a calibrated camera
// (`vservo detect --calibration`) the same points undistorted follow: ud_cx,ud_cy,ud_p1x..ud_p4y.
// Last come inside,reason: for a found frame the 4-character mask of the points that lie in
// the image ("1101"), for a frame not found the detector's reason (MarkerDetection.h).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/eval/DetectionRecord.h>
#include <vservo/io/CsvColumns.h>
#include <vservo/io/OutputFiles.h>

namespace vservo {

CsvColumns detection_columns();
/// The columns after p4y when the points are also given undistorted.
CsvColumns undistorted_columns();
/// The last columns: inside,reason.
CsvColumns status_columns();
/// The header lines of the first two (csv_header).
std::string detection_header();
std::string undistorted_header();
/// The header `vservo detect` writes: detection_header()[,undistorted_header()],inside,reason.
std::string detection_csv_header(bool undistorted);
/// The columns of eval's per_frame.csv and summary.csv.
CsvColumns per_frame_columns();
CsvColumns evaluation_summary_columns();

void write_detection_row(std::ostream &out, const DetectionRecord &record);
/// The row followed by the centre and points of `undistorted` (the same frame's record).
void write_detection_row(std::ostream &out, const DetectionRecord &record, const DetectionRecord &undistorted);

/// Strict reader: exact header (detection_header(), optionally followed by undistorted_header(),
/// whose cells are checked like the others and not returned, then optionally by inside,reason),
/// as many cells per row, found in {1, 0, unreadable}, numbers where the row says found, an
/// inside mask of four 0/1 exactly for found rows, a reason only for rows not found. Without
/// the last two columns a found row's mask is "1111". Accepts CRLF and blanks. Throws
/// std::runtime_error "file:line: expected ...".
std::vector<DetectionRecord> load_detections(const std::filesystem::path &path);

/// DIR/per_frame.csv of `vservo eval`:
/// frame,visible,trusted,found,e1,e2,e3,e4,max_error,success,ms (errors for trusted found frames).
void write_per_frame_csv(std::ostream &out, const std::vector<FrameEvaluation> &frames);

/// DIR/summary.csv of `vservo eval`, one row:
/// frames,visible,trusted,success,success_rate,trusted_found,visible0_found,visible0_not_found,unreadable,
/// median_err_px,p95_err_px,max_err_px,mean_ms,std_ms,median_ms,visible0_within_tolerance (empty
/// cells when undefined).
void write_summary_csv(std::ostream &out, const EvaluationSummary &summary);

/// The detections CSV as an output of `vservo detect` (recognised by its header).
OutputKind detections_output_kind();

/// The files `vservo eval` writes into its output directory: summary.txt, summary.csv,
/// per_frame.csv and the plots of tools/plot_eval.py.
std::vector<OutputKind> eval_output_kinds();

}  // namespace vservo
