// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A live camera or a video file as the servo loop's image source (`vservo servo --camera
// N|PATH`): the frames of io/CameraFrameSource, one per step, without ground truth. The robot's
// pose does not change what it sees: the camera is real, or the video was recorded.

#include <optional>
#include <string>

#include <vservo/io/CameraFrameSource.h>
#include <vservo/loop/ImageSource.h>

namespace vservo {

class CameraImageSource final : public ImageSource {
public:
  /// `camera`: an index ("0"), a device ("/dev/video0") or a video file (CameraFrameSource's
  /// errors when nothing opens). `image_size`: the loop's camera's; a frame of another size is
  /// refused, naming the frame and both sizes (the calibration is of another camera).
  CameraImageSource(const std::string &camera, const cv::Size &image_size);

  /// The next frame, whatever `k` and `world_T_camera`; nullopt when the stream ends (the end
  /// of the video, a camera unplugged, or a read interrupted by a signal: Ctrl-C).
  std::optional<Acquisition> acquire(std::size_t k, const vpHomogeneousMatrix &world_T_camera) override;
  std::size_t expected_frames() const override { return 0; }
  /// The camera as given ("0", "/dev/video0", the video's path).
  std::string name() const override { return camera_; }

  /// The stream's frame period (1 / its frame rate), seconds; nullopt when it reports none.
  std::optional<double> frame_period() const;

private:
  std::string camera_;
  cv::Size image_size_;
  CameraFrameSource frames_;
};

}  // namespace vservo
