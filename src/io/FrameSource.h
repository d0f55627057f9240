// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The frames a command reads: image files, directories of images and video files.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <vservo/core/ImageInput.h>

namespace vservo {

/// Opens `path` with FFmpeg, else OpenCV's own Motion-JPEG AVI reader. These read vservo's
/// videos (Motion-JPEG AVI) and every common container; the other backends OpenCV would try
/// on a file that neither reads (GStreamer, ...) load plugins that print and, on failure, leak.
bool open_video(cv::VideoCapture &video, const std::filesystem::path &path);

struct Frame {
  /// File name without directory, or `<video file name>#<index>` (index from 0) for video frames;
  /// when two inputs of one run share a file name, the path as given instead (names are unique).
  std::string name;
  /// 8-bit BGR; empty when the frame could not be read (then `error` says why).
  cv::Mat image;
  std::string error;
};

/// Reads the inputs in the order given; a directory contributes its image files sorted by
/// name. A frame that cannot be read (unreadable, zero bytes, not the format its extension
/// says, truncated PNG/JPEG, a video that ends before its declared frame count) is returned
/// with `error` set, never skipped. The libraries' own warnings are kept off the console.
class FrameSource {
public:
  /// Throws std::runtime_error for an input that does not exist, a directory without images
  /// or a file given twice.
  explicit FrameSource(const std::vector<std::string> &inputs);

  /// The next frame, or nullopt after the last.
  std::optional<Frame> next();

  /// Frames still to come as far as known in advance (videos by their declared count).
  std::size_t expected_count() const { return expected_; }

private:
  struct Input {
    std::filesystem::path path;
    bool video = false;
    std::string name;  ///< the frame name (a video's frames add #index)
  };
  void name_inputs();
  std::optional<Frame> next_video_frame();

  std::vector<Input> inputs_;
  std::size_t position_ = 0;
  std::size_t expected_ = 0;
  cv::VideoCapture video_;
  bool video_open_ = false;
  long video_index_ = 0;
  long video_declared_ = 0;
};

/// Reads one image as 8-bit BGR; on failure the frame's image is empty and `error` says why.
Frame read_image_frame(const std::filesystem::path &path);

}  // namespace vservo
