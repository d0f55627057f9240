#include "sim/SceneRenderer.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>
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
      degradation_(degradation), marker_(vpImageSimulator::COLORED),
      background_plate_{cv::Size(static_cast<int>(background.getWidth()), static_cast<int>(background.getHeight())),
                        kBackgroundWidthM, kBackgroundHeightM}
{
  init_simulator(marker_, marker_artwork, marker_plate_);
  vpImageConvert::convert(background, background_bgr_);
}

void SceneRenderer::render_planes(const vpHomogeneousMatrix &world_T_camera,
                                  const vpHomogeneousMatrix &world_T_marker, vpImage<vpRGBa> &image)
{
  // vpImageSimulator never fills the last row and column of its target (its region of
  // interest stops one short): render one larger and crop.
  const cv::Size canvas_size(kImageWidth + 1, kImageHeight + 1);
  const vpHomogeneousMatrix camera_T_world = world_T_camera.inverse();
  // Where the background plane is not seen the view is black.
  cv::warpPerspective(background_bgr_, canvas_bgr_,
                      artwork_to_image(camera_, camera_T_world * background_pose(), background_plate_), canvas_size,
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
  vpImageConvert::convert(canvas_bgr_, canvas_);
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
