// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// What the servo loop sees, one frame per step: the image source plugged into it (ServoLoop.h).
// A source gives an image for a detector (the rendered scene, a video, a live camera) or the
// servoed points measured without one (exact projections), with the scene's truth when it
// knows it, and says when it has ended.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/camera/CameraModel.h>

namespace vservo {

/// The scene as it was when a frame was taken, for the loop's true errors.
struct FrameTruth {
  vpHomogeneousMatrix world_T_marker;  ///< the marker's true pose (its frame: the servoed points' frame)
  CameraModel camera;                  ///< the camera that took the frame (its exact projections and image)
};

/// The servoed points as a source measures them itself, without a detector: in normalised
/// image coordinates (x, y) = (X / Z, Y / Z), the camera's intrinsics already applied, so an
/// exact projection reaches the features without a round trip through pixels.
struct MeasuredPoints {
  bool found = false;                   ///< false: a dropped frame (then `normalised` is empty)
  std::vector<cv::Point2d> normalised;  ///< one per servoed point, in ServoedPoints order
};

/// One frame of a source.
struct Acquisition {
  cv::Mat image;                          ///< BGR, for the detector; empty when `measured` is set
  std::optional<MeasuredPoints> measured; ///< set by a source that measures the points itself
  std::optional<FrameTruth> truth;        ///< nullopt: no ground truth (a video, a live camera)
  int unpainted_px = 0;                   ///< image pixels the renderer left unpainted (0 for other sources)
};

class ImageSource {
public:
  virtual ~ImageSource() = default;

  /// Frame `k` (the loop asks for 0, 1, 2, ... in order) taken with the robot's camera at
  /// `world_T_camera` (a simulated source renders or projects from there; a real camera ignores
  /// it). nullopt when the source has ended: it sets the run's length.
  virtual std::optional<Acquisition> acquire(std::size_t k, const vpHomogeneousMatrix &world_T_camera) = 0;

  /// The number of frames it will give when known beforehand (a motion's poses), else 0 (a
  /// video or a camera runs until it ends): for progress lines only.
  virtual std::size_t expected_frames() const = 0;

  /// The run's name in its summary (`motion` of summary.csv): the motion's name, a video's path.
  virtual std::string name() const = 0;
};

}  // namespace vservo
