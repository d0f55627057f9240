// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The rendered scene as the servo loop's image source: the marker follows a motion file and the
// renderer draws what the robot's camera sees from where it is, with the scene's truth.

#include <vservo/loop/ImageSource.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/SceneRenderer.h>

namespace vservo {

class RenderedScene final : public ImageSource {
public:
  /// Frame k shows the marker at pose k of `motion` (one frame per pose). Both must outlive the source.
  RenderedScene(const MarkerMotion &motion, SceneRenderer &renderer);

  std::optional<Acquisition> acquire(std::size_t k, const vpHomogeneousMatrix &world_T_camera) override;
  std::size_t expected_frames() const override { return motion_.world_T_marker.size(); }
  std::string name() const override { return motion_.name; }

private:
  const MarkerMotion &motion_;
  SceneRenderer &renderer_;
  CameraModel camera_;
};

}  // namespace vservo
