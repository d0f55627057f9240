#pragma once
// The camera view of the closed loop with the detected points and their targets drawn, and
// a video file of it.

#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "sim/ClosedLoop.h"

namespace vservo {

/// A copy of the frame with targets (red crosses), detected points (green circles), exact
/// projections (small blue dots) and the step number drawn on it.
cv::Mat annotate_loop_frame(const LoopFrame &frame);

/// Motion-JPEG .avi of annotated loop frames.
class LoopVideoWriter {
public:
  /// Throws naming the file when OpenCV cannot open it for writing.
  LoopVideoWriter(const std::filesystem::path &path, double frames_per_second);
  void write(const LoopFrame &frame);

private:
  cv::VideoWriter writer_;
};

}  // namespace vservo
