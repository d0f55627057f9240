// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/FrameSource.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include <vservo/core/InputPath.h>
#include <vservo/core/SilencedStderr.h>

namespace vservo {

bool open_video(cv::VideoCapture &video, const std::filesystem::path &path)
{
  for (const int backend : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG})
    if (video.open(path.string(), backend))
      return true;
  return false;
}


Frame read_image_frame(const std::filesystem::path &path)
{
  Frame frame;
  frame.name = path.filename().string();
  frame.image = decode_image_file(path, frame.error);
  return frame;
}

FrameSource::FrameSource(const std::vector<std::string> &inputs)
{
  for (const std::string &text : inputs) {
    const std::filesystem::path path(text);
    const std::string problem = regular_file_problem(path);
    if (problem == "no such file")
      throw std::runtime_error("input " + text + ": no such file or directory");
    if (!problem.empty() && problem != "a directory")
      throw std::runtime_error("input " + text + ": " + problem + "; expected image files, directories of images or "
                               "video files");
    if (problem == "a directory") {
      std::vector<std::filesystem::path> images;
      for (const auto &entry : std::filesystem::directory_iterator(path))
        if (std::error_code ignored; entry.is_regular_file(ignored) && is_image_file_name(entry.path()))
          images.push_back(entry.path());
      if (images.empty())
        throw std::runtime_error("input directory " + text + " holds no image files (png, jpg, ppm, pgm, bmp, tif)");
      std::sort(images.begin(), images.end());
      for (const auto &image : images)
        inputs_.push_back({image, false, ""});
      expected_ += images.size();
    } else if (is_image_file_name(path)) {
      inputs_.push_back({path, false, ""});
      ++expected_;
    } else {
      inputs_.push_back({path, true, ""});
      const SilencedStderr quiet;
      cv::VideoCapture probe;
      if (open_video(probe, path))
        expected_ += static_cast<std::size_t>(std::max(0.0, probe.get(cv::CAP_PROP_FRAME_COUNT)));
    }
  }
  name_inputs();
}

void FrameSource::name_inputs()
{
  // A file given twice (directly and through its directory, or twice by name) would give two
  // rows of one frame: refused. Files of the same name in different folders are named by
  // their path as given, so that every frame name of the run is unique.
  std::map<std::filesystem::path, std::string> seen;
  std::map<std::string, int> base_count;
  for (const Input &input : inputs_) {
    std::error_code error;
    const std::filesystem::path real = std::filesystem::weakly_canonical(input.path, error);
    const auto [previous, inserted] = seen.emplace(error ? input.path : real, input.path.string());
    if (!inserted)
      throw std::runtime_error("input " + input.path.string() + " is given twice (also as " + previous->second + ")");
    ++base_count[input.path.filename().string()];
  }
  for (Input &input : inputs_) {
    const std::string base = input.path.filename().string();
    input.name = base_count[base] > 1 ? input.path.lexically_normal().string() : base;
  }
}

std::optional<Frame> FrameSource::next_video_frame()
{
  const Input &input = inputs_[position_];
  const std::string &base = input.name;
  // FFmpeg prints decoding warnings per damaged frame; the frame is reported by name instead.
  const SilencedStderr quiet;
  if (!video_open_) {
    open_video(video_, input.path);
    video_index_ = 0;
    if (!video_.isOpened()) {
      ++position_;
      return Frame{base, cv::Mat(), "cannot open as a video or image"};
    }
    video_open_ = true;
    video_declared_ = static_cast<long>(video_.get(cv::CAP_PROP_FRAME_COUNT));
  }
  Frame frame;
  frame.name = base + "#" + std::to_string(video_index_);
  cv::Mat image;
  if (video_.read(image) && !image.empty()) {
    if (image.channels() == 1)
      cv::cvtColor(image, frame.image, cv::COLOR_GRAY2BGR);
    else
      frame.image = image;
    ++video_index_;
    if (expected_ > 0)
      --expected_;
    return frame;
  }
  video_.release();
  video_open_ = false;
  ++position_;
  if (video_index_ < video_declared_) {
    // The container promised more frames than could be decoded: record that once.
    frame.error = "video ended after " + std::to_string(video_index_) + " of " + std::to_string(video_declared_) +
                  " declared frames";
    expected_ -= std::min<std::size_t>(expected_, static_cast<std::size_t>(video_declared_ - video_index_));
    return frame;
  }
  return next();
}

std::optional<Frame> FrameSource::next()
{
  if (position_ >= inputs_.size())
    return std::nullopt;
  if (inputs_[position_].video)
    return next_video_frame();
  if (expected_ > 0)
    --expected_;
  const Input &input = inputs_[position_++];
  Frame frame = read_image_frame(input.path);
  frame.name = input.name;
  return frame;
}

}  // namespace vservo
