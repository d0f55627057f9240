// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/LoopVideo.h>

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include <vservo/core/SilencedStderr.h>
#include <vservo/io/OutputFiles.h>

namespace vservo {

cv::Mat annotate_loop_frame(const LoopFrame &frame)
{
  cv::Mat out = frame.image.clone();
  const cv::Scalar red(0, 0, 255), green(0, 255, 0), blue(255, 64, 0);
  for (const cv::Point2d &t : frame.targets)
    cv::drawMarker(out, t, red, cv::MARKER_CROSS, 24, 2, cv::LINE_AA);
  for (const cv::Point2d &p : frame.used_detected)
    cv::circle(out, p, 9, green, 2, cv::LINE_AA);
  for (const cv::Point2d &p : frame.exact)
    cv::circle(out, p, 2, blue, cv::FILLED, cv::LINE_AA);
  const std::string label =
      "step " + std::to_string(frame.step) + (frame.detection.found ? "" : "  MARKER NOT FOUND");
  cv::putText(out, label, cv::Point(16, 36), cv::FONT_HERSHEY_SIMPLEX, 1.0, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
  cv::putText(out, label, cv::Point(16, 36), cv::FONT_HERSHEY_SIMPLEX, 1.0, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  return out;
}

LoopVideoWriter::LoopVideoWriter(const std::filesystem::path &path, double frames_per_second,
                                 const cv::Size &frame_size)
    : path_(path), temporary_(temporary_path(path))
{
  if (path.extension() != ".avi")
    throw std::runtime_error("video " + path.string() + ": the name must end in .avi (a Motion-JPEG AVI)");
  const SilencedStderr quiet;
  writer_.open(temporary_.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), frames_per_second,
               frame_size);
  if (!writer_.isOpened())
    throw std::runtime_error("cannot open video '" + path.string() + "' for writing (Motion-JPEG .avi)");
}

LoopVideoWriter::~LoopVideoWriter()
{
  if (!finished_) {
    writer_.release();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void LoopVideoWriter::write(const LoopFrame &frame) { writer_.write(annotate_loop_frame(frame)); }

void LoopVideoWriter::finish()
{
  writer_.release();
  // cv::VideoWriter reports no write error: a short write (a full disk) shows as a RIFF size
  // that the file does not reach.
  if (!is_complete_avi(temporary_))
    throw std::runtime_error("cannot write the video " + path_.string() + " (disk full or file too large?); nothing "
                             "was replaced");
  check_not_interrupted(path_);
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error)
    throw std::runtime_error("cannot rename " + temporary_.string() + " to " + path_.string() + ": " + error.message());
  finished_ = true;
}

}  // namespace vservo
