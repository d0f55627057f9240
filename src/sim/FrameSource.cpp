#include "sim/FrameSource.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vservo {
namespace {

std::string lower_extension(const std::filesystem::path &path)
{
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// The last bytes of a file, to recognise truncation: OpenCV decodes a cut-off JPEG with a
/// warning only, filling the missing rows with grey.
std::string file_tail(const std::filesystem::path &path, std::size_t count)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  const std::streamoff start = std::max<std::streamoff>(0, size - static_cast<std::streamoff>(count));
  in.seekg(start);
  std::string tail(static_cast<std::size_t>(size - start), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  return tail;
}

std::string truncation_error(const std::filesystem::path &path)
{
  const std::string ext = lower_extension(path);
  if (ext == ".png") {
    // A PNG ends with the 12-byte IEND chunk.
    const std::string tail = file_tail(path, 12);
    if (tail.size() < 12 || tail.compare(4, 4, "IEND") != 0)
      return "truncated PNG (no IEND chunk at the end)";
  } else if (ext == ".jpg" || ext == ".jpeg") {
    const std::string tail = file_tail(path, 2);
    if (tail.size() < 2 || static_cast<unsigned char>(tail[0]) != 0xFF || static_cast<unsigned char>(tail[1]) != 0xD9)
      return "truncated JPEG (no end-of-image marker)";
  }
  return "";
}

}  // namespace

bool is_image_file_name(const std::filesystem::path &path)
{
  static const std::array<const char *, 8> extensions{".png", ".jpg", ".jpeg", ".ppm", ".pgm", ".bmp", ".tif", ".tiff"};
  const std::string ext = lower_extension(path);
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

Frame read_image_frame(const std::filesystem::path &path)
{
  Frame frame;
  frame.name = path.filename().string();
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) {
    frame.error = "cannot read: " + error.message();
    return frame;
  }
  if (size == 0) {
    frame.error = "empty file (0 bytes)";
    return frame;
  }
  frame.error = truncation_error(path);
  if (!frame.error.empty())
    return frame;
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (image.empty())
    frame.error = "not a readable image";
  else
    frame.image = image;
  return frame;
}

FrameSource::FrameSource(const std::vector<std::string> &inputs)
{
  for (const std::string &text : inputs) {
    const std::filesystem::path path(text);
    if (!std::filesystem::exists(path))
      throw std::runtime_error("input " + text + ": no such file or directory");
    if (std::filesystem::is_directory(path)) {
      std::vector<std::filesystem::path> images;
      for (const auto &entry : std::filesystem::directory_iterator(path))
        if (entry.is_regular_file() && is_image_file_name(entry.path()))
          images.push_back(entry.path());
      if (images.empty())
        throw std::runtime_error("input directory " + text + " holds no image files (png, jpg, ppm, pgm, bmp, tif)");
      std::sort(images.begin(), images.end());
      for (const auto &image : images)
        inputs_.push_back({image, false});
      expected_ += images.size();
    } else if (is_image_file_name(path)) {
      inputs_.push_back({path, false});
      ++expected_;
    } else {
      inputs_.push_back({path, true});
      cv::VideoCapture probe(path.string());
      if (probe.isOpened())
        expected_ += static_cast<std::size_t>(std::max(0.0, probe.get(cv::CAP_PROP_FRAME_COUNT)));
    }
  }
}

std::optional<Frame> FrameSource::next_video_frame()
{
  const Input &input = inputs_[position_];
  const std::string base = input.path.filename().string();
  if (!video_open_) {
    video_.open(input.path.string());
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
  return read_image_frame(inputs_[position_++].path);
}

}  // namespace vservo
