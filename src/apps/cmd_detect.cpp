// SPDX-License-Identifier: GPL-2.0-or-later
// vservo detect: runs a marker detector on images, directories of images, videos or a live
// camera and writes one CSV row per frame (frame,found,ms,cx,cy,p1x..p4y,inside,reason).

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "apps/CameraArguments.h"
#include "apps/Commands.h"
#include "apps/ShareDirectory.h"
#include "apps/DetectionWindow.h"
#include "apps/DetectorOptions.h"
#include <vservo/core/TextInput.h>
#include <vservo/core/TextList.h>
#include <vservo/eval/DetectionCsv.h>
#include <vservo/eval/DetectionEvaluation.h>
#include <vservo/eval/UndistortedPoints.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/features/MarkerKind.h>
#include <vservo/features/MarkerPose.h>
#include <vservo/io/CameraFrameSource.h>
#include <vservo/io/CommandLine.h>
#include <vservo/io/FrameSource.h>
#include <vservo/io/InterruptRequest.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/io/TaggedImage.h>
#include <vservo/sim/MarkerTextures.h>

namespace vservo::cli {
namespace {

/// The frame with the points numbered 1..4, the quadrilateral and the centre drawn on it.
cv::Mat annotated(const cv::Mat &image, const DetectionRecord &r)
{
  cv::Mat out = image.clone();
  const int shift = 4;  // sub-pixel drawing: coordinates in 1/16 px
  const auto fixed = [](const cv::Point2d &p) { return cv::Point(cvRound(p.x * 16), cvRound(p.y * 16)); };
  if (r.status != DetectionStatus::found) {
    cv::putText(out, "not found", {20, 40}, cv::FONT_HERSHEY_SIMPLEX, 1.0, {0, 0, 255}, 2, cv::LINE_AA);
    return out;
  }
  for (int k = 0; k < 4; ++k)
    cv::line(out, fixed(r.points[k]), fixed(r.points[(k + 1) % 4]), {0, 255, 255}, 1, cv::LINE_AA, shift);
  for (int k = 0; k < 4; ++k) {
    cv::circle(out, fixed(r.points[k]), 6 * 16, {255, 0, 255}, 2, cv::LINE_AA, shift);
    cv::putText(out, std::to_string(k + 1), cv::Point(r.points[k]) + cv::Point(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.8,
                {255, 255, 255}, 2, cv::LINE_AA);
  }
  cv::drawMarker(out, cv::Point(r.center), {255, 255, 255}, cv::MARKER_CROSS, 14, 2);
  return out;
}

/// The annotated image's file name for a frame, unique within the run: "a.png" stays a.png, a
/// video frame "clip.avi#7" becomes clip.avi#7.png, a frame named by its path
/// ("../x/dirA/a.png", when two inputs share a name) becomes x_dirA_a.png.
std::string annotation_name(const std::string &frame, std::set<std::string> &used)
{
  const std::filesystem::path path(frame);
  std::string name;
  for (const std::filesystem::path &part : path.parent_path())
    if (part != "." && part != ".." && part != "/")
      name += part.string() + "_";
  name += is_image_file_name(path) ? path.stem().string() : path.filename().string();
  // A leading dot would hide the file (and make it no "*.png" of a later run).
  name.erase(0, name.find_first_not_of('.'));
  std::string unique = name + ".png";
  for (int k = 2; !used.insert(unique).second; ++k)
    unique = name + "-" + std::to_string(k) + ".png";
  return unique;
}

/// Refuses an annotation directory that is, or holds, one of the inputs or the detections CSV:
/// the new annotations replace it whole.
void check_annotation_directory(const std::filesystem::path &dir, const std::vector<std::string> &inputs,
                                const std::filesystem::path &csv)
{
  std::error_code error;
  const std::filesystem::path annotate = std::filesystem::weakly_canonical(std::filesystem::absolute(dir), error);
  const std::filesystem::path out = std::filesystem::weakly_canonical(std::filesystem::absolute(csv), error);
  if (std::mismatch(annotate.begin(), annotate.end(), out.begin(), out.end()).first == annotate.end())
    throw UsageError("detect: --out " + csv.string() + " lies inside --annotate " + dir.string() +
                     "; put the CSV beside the annotations");
  for (const std::string &input : inputs) {
    const std::filesystem::path path = std::filesystem::weakly_canonical(std::filesystem::absolute(input), error);
    if (std::mismatch(annotate.begin(), annotate.end(), path.begin(), path.end()).first == annotate.end())
      throw UsageError("detect: --annotate " + dir.string() + " holds the input " + input +
                       "; give the annotations a directory of their own");
  }
}

/// INPUT as given, with "-" replaced by the names standard input lists (one a line; blank lines
/// and a CR before the newline ignored).
std::vector<std::string> input_names(const std::vector<std::string> &given)
{
  std::vector<std::string> names;
  for (const std::string &input : given) {
    if (!is_standard_stream(input)) {
      names.push_back(input);
      continue;
    }
    std::istringstream lines(read_text_input(input, "detect: the INPUT list"));
    const std::size_t before = names.size();
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line.back() == '\r')
        line.pop_back();
      if (!line.empty())
        names.push_back(line);
    }
    if (names.size() == before)
      throw UsageError("detect: INPUT - (standard input) listed no file; expected one file or directory name a line");
  }
  return names;
}

/// The marker printed by `vservo texture --print` (its artwork on the 250 mm plate): where the
/// window's pose of the marker comes from.
struct PrintedMarker {
  MarkerArtwork artwork;
  Plate plate;
};

PrintedMarker printed_marker(const std::string &marker, const std::string &texture)
{
  PrintedMarker printed{make_marker_artwork(parse_marker_kind(marker), texture), {}};
  printed.plate.artwork_size =
      cv::Size(static_cast<int>(printed.artwork.image.getWidth()), static_cast<int>(printed.artwork.image.getHeight()));
  return printed;
}

/// What may explain a run in which no readable frame showed the marker: the options whose
/// defaults fit another marker than the one the frames show.
std::string not_found_hint(const std::string &marker, const CommandLine &cl)
{
  if (marker == "texture" && !cl.has("reference"))
    return "the texture reference is the default picture (ViSP's Klimt image from visp-images-data); pass "
           "--reference IMG for another printed picture (the RoVi1 course's texture marker: Marker3.ppm)";
  if (marker == "apriltag")
    return "the detector looks for tag id " + (cl.has("tag-id") ? cl.text("tag-id") : std::string("0")) +
           " of the family " + (cl.has("family") ? cl.text("family") : std::string("36h11")) +
           "; --tag-id and --family choose others";
  return "check that the frames show the " + marker + " marker (--marker chooses the detector)";
}

}  // namespace

int run_detect(const Arguments &args)
{
  CommandLine cl("detect",
                 "Runs a marker detector on every frame of the inputs and writes one CSV row per frame:\n"
                 "frame,found,ms,cx,cy,p1x,p1y,p2x,p2y,p3x,p3y,p4x,p4y,inside,reason (points in the ground-truth\n"
                 "order, pixels with (0,0) the centre of the top-left pixel; empty cells when not found; found =\n"
                 "'unreadable' for a frame that could not be read; a plate at least half in view is reported\n"
                 "with all four points from its fitted model, inside = which lie in the image, such as 1101;\n"
                 "reason = why a frame was not found). INPUT: image files, directories (their\n"
                 "images in sorted order) or video files (frames named <video>#<index>, from 0). With --camera\n"
                 "the frames come from a camera until Ctrl-C, q in the window or --frames; rows are flushed as\n"
                 "they come, to .FILE.live-<pid>.csv beside FILE.csv until the run ends (kept if the run is\n"
                 "killed; to standard output with --out -). Ctrl-C on INPUT files stops without writing:\n"
                 "FILE.csv stays as it was. Try it: docs/webcam.md.");
  cl.value("marker", "NAME", "marker detector: " + join_list(marker_kind_names()))
      .value("config", "FILE", "detector parameters: a YAML file, or a shipped config's name (color, texture, ...: the config/ folder of vservo --data-dir); default: built-in", std::nullopt,
             true)
      .standard_input()
      .flag("track", "tracking mode: search around the previous frame's result first")
      .value("camera", "N|/dev/videoN",
             "read a camera (an index or a device; a video file is read the same way) instead of INPUT, in "
             "tracking mode; frames named camera<N>#<index>",
             std::nullopt, true)
      .value("frames", "K", "stop after K frames", std::nullopt, true)
      .flag("display", "show each frame with the detected points, their order, the centre and the detection time "
                       "in a ViSP window (vpDisplayX, else vpDisplayOpenCV); a click or q stops");
  declare_camera_options(cl, "calibrated camera (ViSP's camera XML, its model with distortion when given): adds the "
                             "undistorted points ud_cx,ud_cy,ud_p1x..ud_p4y after p4y; without it, the default camera "
                             "(1024 x 768, f = 823 px, principal point (512, 384), no distortion), no extra columns");
  cl.value("annotate", "DIR", "also write each frame with the detected points drawn to DIR", std::nullopt, true)
      .value("out", "FILE.csv", "the detections CSV")
      .standard_output()
      .positionals("INPUT", "image files, directories of images, video files (none with --camera); - reads their "
                   "names from standard input, one a line", 0)
      .standard_input();
  declare_detector_parameter_options(cl);
  if (!cl.parse(args))
    return 0;

  const std::string marker = cl.choice("marker", marker_kind_names());
  std::unique_ptr<MarkerDetector> detector =
      make_detector(marker, cl.has("config") ? data_file_argument(cl.text("config"), "config", ".yml", "--config").string() : "",
                    detector_parameter_overrides(cl));
  const bool live = cl.has("camera");
  if (live == !cl.positional_values().empty())
    throw UsageError(live ? "detect: give --camera or INPUT files, not both"
                          : "detect: expected at least 1 INPUT (or --camera N)");
  long frame_limit = -1;
  if (cl.has("frames") && (frame_limit = cl.integer("frames")) < 1)
    throw UsageError("detect: --frames must be a whole number >= 1, got '" + cl.text("frames") + "'");
  const std::optional<CameraCalibration> calibration = camera_calibration_from(cl);
  const vpCameraParameters camera = calibration ? calibration->camera : course_camera().parameters;
  std::optional<FrameSource> files;
  std::optional<CameraFrameSource> camera_frames;
  if (live)
    camera_frames.emplace(cl.text("camera"));
  else
    files.emplace(input_names(cl.positional_values()));
  std::optional<DetectionWindow> window;
  std::optional<PrintedMarker> printed;
  if (cl.flag_set("display")) {
    window.emplace("vservo detect --marker " + marker);
    printed = printed_marker(marker, marker == "texture" && cl.has("reference") ? cl.text("reference") : "");
  }
  const std::filesystem::path out_path = cl.text("out");
  const bool to_standard_output = is_standard_stream(out_path);
  if (!to_standard_output)
    check_replaceable(out_path, detections_output_kind(), "vservo detect", "--out");
  std::optional<OutputDirectory> annotations;
  std::set<std::string> annotation_names;
  if (cl.has("annotate")) {
    check_annotation_directory(cl.text("annotate"), cl.positional_values(), out_path);
    annotations.emplace(cl.text("annotate"), "vservo detect", std::vector<OutputKind>{image_kind("*.png")}, "--annotate");
  }
  const bool track = cl.flag_set("track") || live;

  // A live run's rows are the only record of what the camera saw: kept when the run is killed.
  std::optional<AtomicTextFile> csv_file;
  if (!to_standard_output)
    csv_file.emplace(out_path, live ? KilledRunTemporary::kept : KilledRunTemporary::removed);
  std::ostream &csv = to_standard_output ? std::cout : csv_file->stream();
  csv << detection_csv_header(calibration.has_value()) << '\n';
  std::size_t count = 0, found = 0, unreadable = 0;
  std::vector<double> times;
  MarkerDetection previous;
  auto last_progress = std::chrono::steady_clock::now();
  InterruptRequest interrupt;
  std::string stopped_by;
  while (true) {
    if (interrupt.requested() || (frame_limit > 0 && static_cast<long>(count) >= frame_limit)) {
      stopped_by = interrupt.requested() ? "Ctrl-C" : "--frames";
      break;
    }
    std::optional<Frame> frame = live ? camera_frames->next() : files->next();
    if (!frame)
      break;
    ++count;
    if (live && count == 1)
      std::cerr << "detect: camera " << cl.text("camera") << ": " << frame->image.cols << " x " << frame->image.rows
                << " px frames; Ctrl-C" << (window ? ", q in the window" : "") << " or --frames K stops\n";
    DetectionRecord record;
    if (frame->image.empty()) {
      ++unreadable;
      record.frame = frame->name;
      record.status = DetectionStatus::unreadable;
      std::cerr << "detect: unreadable frame " << frame->name << ": " << frame->error << '\n';
      previous = MarkerDetection::not_found();
    } else {
      if (calibration)
        check_calibrated_size(*calibration, frame->image.size(), frame->name);
      const auto start = std::chrono::steady_clock::now();
      const MarkerDetection detection = track ? detector->track(frame->image, previous) : detector->detect(frame->image);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      previous = detection;
      times.push_back(ms);
      found += detection.found ? 1 : 0;
      record = to_detection_record(frame->name, detection, ms);
      if (annotations)
        write_tagged_image(annotations->file(annotation_name(frame->name, annotation_names)),
                           annotated(frame->image, record));
      if (window && !window->show(frame->image, record,
                                  marker_pose_from_detection(detection, printed->artwork, printed->plate, camera),
                                  camera))
        stopped_by = "the window";
    }
    if (calibration)
      write_detection_row(csv, record, undistorted_record(record, camera));
    else
      write_detection_row(csv, record);
    csv.flush();
    if (!stopped_by.empty())
      break;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_progress > std::chrono::seconds(2)) {
      std::cerr << "detect: " << count << " frames done, "
                << (live ? std::string("Ctrl-C to stop") : std::to_string(files->expected_count()) + " to go") << '\n';
      last_progress = now;
    }
  }
  if (stopped_by.empty() && interrupt.requested())
    stopped_by = "Ctrl-C";  // it ended a camera read that was waiting
  if (interrupt.requested() && !live)
    throw Interrupted("stopped by Ctrl-C after " + std::to_string(count) + " of " +
                      std::to_string(files->expected_count() + count) + " frames; " + out_path.string() +
                      (annotations ? " and " + annotations->path().string() : std::string()) + " were left as they were");
  if (live)
    interrupt.accept_as_end_of_input();  // a camera has no other end
  if (csv_file)
    csv_file->finish_writing();  // a full disk fails here, before the annotations replace theirs
  else if (!std::cout.flush())
    throw std::runtime_error("detect: write error on standard output (--out -)");
  if (annotations)
    annotations->commit();
  if (csv_file)
    csv_file->commit();
  if (!stopped_by.empty())
    std::cerr << "detect: stopped by " << stopped_by << " after " << count << " frames\n";
  const RuntimeStats runtime = runtime_stats(times);
  std::cerr << "detect: " << count << " frames, " << found << " found, " << (count - found - unreadable)
            << " not found, " << unreadable << " unreadable; median " << runtime.median << " ms per frame; wrote "
            << (to_standard_output ? std::string("standard output") : out_path.string()) << '\n';
  if (found == 0 && count > unreadable)
    std::cerr << "detect: no frame showed the marker: " << not_found_hint(marker, cl) << '\n';
  return 0;
}

}  // namespace vservo::cli
