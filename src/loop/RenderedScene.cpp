// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/RenderedScene.h>

namespace vservo {

RenderedScene::RenderedScene(const MarkerMotion &motion, SceneRenderer &renderer)
    : motion_(motion), renderer_(renderer), camera_{renderer.camera(), renderer.image_size()}
{
}

std::optional<Acquisition> RenderedScene::acquire(std::size_t k, const vpHomogeneousMatrix &world_T_camera)
{
  if (k >= motion_.world_T_marker.size())
    return std::nullopt;
  Acquisition frame;
  frame.image = renderer_.render_bgr(world_T_camera, motion_.world_T_marker[k], k);
  frame.truth = FrameTruth{motion_.world_T_marker[k], camera_};
  frame.unpainted_px = renderer_.unpainted_pixels();
  return frame;
}

}  // namespace vservo
