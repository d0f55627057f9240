#include "sim/SceneRenderer.h"

#include <algorithm>

#include <visp3/core/vpImageConvert.h>

#include "sim/Scene.h"

namespace vservo {
namespace {

void init_simulator(vpImageSimulator &simulator, const vpImage<vpRGBa> &texture, const Plate &plate)
{
  std::array<vpColVector, 4> corners = simulator_corners(plate);
  simulator.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  simulator.init(texture, corners.data());
}

}  // namespace

SceneRenderer::SceneRenderer(const vpImage<vpRGBa> &marker_artwork, const vpImage<vpRGBa> &background,
                             const ImageDegradation &degradation)
    : camera_(scene_camera()),
      marker_plate_{cv::Size(static_cast<int>(marker_artwork.getWidth()), static_cast<int>(marker_artwork.getHeight())),
                    kMarkerPlateSizeM, kMarkerPlateSizeM},
      degradation_(degradation), marker_(vpImageSimulator::COLORED), background_(vpImageSimulator::COLORED)
{
  init_simulator(marker_, marker_artwork, marker_plate_);
  const Plate background_plate{
      cv::Size(static_cast<int>(background.getWidth()), static_cast<int>(background.getHeight())), kBackgroundWidthM,
      kBackgroundHeightM};
  init_simulator(background_, background, background_plate);
  // Where neither plane is seen the view is black, never the previous frame.
  background_.setCleanPreviousImage(true, vpColor::black);
}

void SceneRenderer::render_planes(const vpHomogeneousMatrix &world_T_camera,
                                  const vpHomogeneousMatrix &world_T_marker, vpImage<vpRGBa> &image)
{
  // vpImageSimulator never fills the last row and column of its target (its region of
  // interest stops one short): render one larger and crop.
  const vpHomogeneousMatrix camera_T_world = world_T_camera.inverse();
  // The background only depends on the camera: a camera that has not moved (the synthetic
  // sequences' fixed camera, a loop at rest) reuses the last background view.
  if (!background_camera_ || !(*background_camera_ == world_T_camera)) {
    background_view_.resize(kImageHeight + 1, kImageWidth + 1);
    background_.setCameraPosition(camera_T_world * background_pose());
    background_.getImage(background_view_, camera_);
    background_camera_ = world_T_camera;
  }
  canvas_ = background_view_;
  // The marker is always in front of the background: drawn last, it needs no z-buffer.
  marker_.setCameraPosition(camera_T_world * world_T_marker);
  marker_.getImage(canvas_, camera_);
  image.resize(kImageHeight, kImageWidth);
  for (unsigned i = 0; i < kImageHeight; ++i)
    std::copy(canvas_[i], canvas_[i] + kImageWidth, image[i]);
}

void SceneRenderer::render(const vpHomogeneousMatrix &world_T_camera, const vpHomogeneousMatrix &world_T_marker,
                           vpImage<vpRGBa> &image, std::uint64_t frame_index)
{
  render_planes(world_T_camera, world_T_marker, image);
  if (degradation_.is_identity())
    return;
  cv::Mat bgr;
  vpImageConvert::convert(image, bgr);
  degrade_image(bgr, degradation_, frame_index);
  vpImageConvert::convert(bgr, image);
}

cv::Mat SceneRenderer::render_bgr(const vpHomogeneousMatrix &world_T_camera,
                                  const vpHomogeneousMatrix &world_T_marker, std::uint64_t frame_index)
{
  vpImage<vpRGBa> image;
  render_planes(world_T_camera, world_T_marker, image);
  cv::Mat bgr;
  vpImageConvert::convert(image, bgr);
  degrade_image(bgr, degradation_, frame_index);
  return bgr;
}

}  // namespace vservo
