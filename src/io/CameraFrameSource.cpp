// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/CameraFrameSource.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>

#include <vservo/core/InputPath.h>
#include <vservo/io/FrameSource.h>

namespace vservo {
namespace {

bool is_index(const std::string &text)
{
  return !text.empty() && text.size() < 6 &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

/// OpenCV's backends print a warning per failed attempt while probing a camera; the one-line
/// error below says it all.
class QuietOpenCvLog {
public:
  QuietOpenCvLog() : previous_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {}
  ~QuietOpenCvLog() { cv::utils::logging::setLogLevel(previous_); }
  QuietOpenCvLog(const QuietOpenCvLog &) = delete;
  QuietOpenCvLog &operator=(const QuietOpenCvLog &) = delete;

private:
  cv::utils::logging::LogLevel previous_;
};

}  // namespace

CameraFrameSource::CameraFrameSource(const std::string &camera)
{
  const QuietOpenCvLog quiet;
  if (is_index(camera)) {
    name_ = "camera" + camera;
    // V4L2 only: OpenCV's other camera backends (one over libusb, GStreamer) print and leak
    // when there is no such camera.
    capture_.open(std::stoi(camera), cv::CAP_V4L2);
    if (!capture_.isOpened())
      throw std::runtime_error("camera " + camera + ": no camera opened (index " + camera + ", /dev/video" + camera +
                               " on Linux; `ls /dev/video*` lists the cameras)");
    return;
  }
  const std::filesystem::path path(camera);
  name_ = path.filename().string();
  const std::string problem = regular_file_problem(path);
  if (problem == "no such file")
    throw std::runtime_error("camera " + camera + ": no such device or file");
  // A camera is a character device; anything else but a video file (a FIFO would block the open).
  if (!problem.empty() && !is_character_device(path))
    throw std::runtime_error("camera " + camera + ": " + problem + "; expected a camera device (/dev/videoN) or a "
                             "video file");
  if (camera.rfind("/dev/", 0) == 0)
    capture_.open(camera, cv::CAP_V4L2);
  else
    open_video(capture_, path);
  if (!capture_.isOpened())
    throw std::runtime_error("camera " + camera +
                             ": no camera opened (neither a camera device nor a video OpenCV reads)");
}

std::optional<Frame> CameraFrameSource::next()
{
  cv::Mat image;
  if (!capture_.read(image) || image.empty())
    return std::nullopt;
  Frame frame;
  frame.name = name_ + "#" + std::to_string(index_++);
  if (image.channels() == 1)
    cv::cvtColor(image, frame.image, cv::COLOR_GRAY2BGR);
  else
    frame.image = image;
  return frame;
}

}  // namespace vservo
