#include "sim/LoopVideo.h"

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "sim/Scene.h"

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

LoopVideoWriter::LoopVideoWriter(const std::filesystem::path &path, double frames_per_second)
{
  writer_.open(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), frames_per_second,
               cv::Size(kImageWidth, kImageHeight));
  if (!writer_.isOpened())
    throw std::runtime_error("cannot open video '" + path.string() + "' for writing (Motion-JPEG .avi)");
}

void LoopVideoWriter::write(const LoopFrame &frame) { writer_.write(annotate_loop_frame(frame)); }

}  // namespace vservo
