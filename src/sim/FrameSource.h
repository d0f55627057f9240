#pragma once
// The frames a command reads: image files, directories of images and video files.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace vservo {

struct Frame {
  /// File name without directory, or `<video file name>#<index>` (index from 0) for video frames.
  std::string name;
  /// 8-bit BGR; empty when the frame could not be read (then `error` says why).
  cv::Mat image;
  std::string error;
};

/// Reads the inputs in the order given; a directory contributes its image files sorted by
/// name. A frame that cannot be read (unreadable, zero bytes, truncated PNG/JPEG, a video
/// that ends before its declared frame count) is returned with `error` set, never skipped.
class FrameSource {
public:
  /// Throws std::runtime_error for an input that does not exist or a directory without images.
  explicit FrameSource(const std::vector<std::string> &inputs);

  /// The next frame, or nullopt after the last.
  std::optional<Frame> next();

  /// Frames still to come as far as known in advance (videos by their declared count).
  std::size_t expected_count() const { return expected_; }

private:
  struct Input {
    std::filesystem::path path;
    bool video = false;
  };
  std::optional<Frame> next_video_frame();

  std::vector<Input> inputs_;
  std::size_t position_ = 0;
  std::size_t expected_ = 0;
  cv::VideoCapture video_;
  bool video_open_ = false;
  long video_index_ = 0;
  long video_declared_ = 0;
};

/// True for the file extensions read as single images (png, jpg, jpeg, ppm, pgm, bmp, tif, tiff).
bool is_image_file_name(const std::filesystem::path &path);

/// Reads one image as 8-bit BGR; on failure the frame's image is empty and `error` says why.
Frame read_image_frame(const std::filesystem::path &path);

}  // namespace vservo
