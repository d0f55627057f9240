// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Frames from a live camera (`vservo detect --camera N|/dev/videoN`), through cv::VideoCapture.
// A video file given instead of a camera goes through the same code: the camera path is
// tested without a camera that way.

#include <optional>
#include <string>

#include <opencv2/videoio.hpp>

#include <vservo/io/FrameSource.h>

namespace vservo {

class CameraFrameSource {
public:
  /// `camera`: an index ("0"), a device ("/dev/video0") or a video file. Throws
  /// std::runtime_error "camera 7: ..." when nothing opens.
  explicit CameraFrameSource(const std::string &camera);

  /// The next frame, named `<name>#<index>` (index from 0; name: camera<N> for an index, else
  /// the device's or file's name, as FrameSource names video frames); nullopt when the stream
  /// ends (end of file, camera unplugged).
  std::optional<Frame> next();

  /// The frame rate the camera or video reports (cv::CAP_PROP_FPS); 0 when it reports none.
  double frames_per_second() const { return capture_.get(cv::CAP_PROP_FPS); }

private:
  cv::VideoCapture capture_;
  std::string name_;
  long index_ = 0;
};

}  // namespace vservo
