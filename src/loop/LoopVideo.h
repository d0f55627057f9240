// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The camera view of the closed loop with the detected points and their targets drawn, and
// a video file of it.

#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <vservo/loop/ServoLoop.h>

namespace vservo {

/// A copy of the frame with targets (red crosses), detected points (green circles), exact
/// projections (small blue dots) and the step number drawn on it.
cv::Mat annotate_loop_frame(const LoopFrame &frame);

/// Motion-JPEG .avi of annotated loop frames, written under a temporary name (io/OutputFiles.h)
/// and renamed into place by finish(): an interrupted run never leaves a broken video where a
/// good one was. Destroyed without finish(), it removes the temporary.
class LoopVideoWriter {
public:
  /// Frames of `frame_size` (the renderer's image size). Throws naming the file when its name
  /// does not end in .avi or OpenCV cannot open it.
  LoopVideoWriter(const std::filesystem::path &path, double frames_per_second, const cv::Size &frame_size);
  ~LoopVideoWriter();
  LoopVideoWriter(const LoopVideoWriter &) = delete;
  LoopVideoWriter &operator=(const LoopVideoWriter &) = delete;

  void write(const LoopFrame &frame);
  /// Closes the video and renames it to its final name; throws, leaving the earlier video, when
  /// the file is not a complete AVI (a write failed) or an interrupt is pending.
  void finish();

private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  cv::VideoWriter writer_;
  bool finished_ = false;
};

}  // namespace vservo
