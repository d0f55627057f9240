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
  background_rgba_ = cv::Mat(static_cast<int>(background.getHeight()), static_cast<int>(background.getWidth()), CV_8UC4,
                             const_cast<vpRGBa *>(background.bitmap))
                         .clone();
}

void SceneRenderer::render_canvas(const vpHomogeneousMatrix &world_T_camera, const vpHomogeneousMatrix &world_T_marker)
{
  // vpImageSimulator never fills the last row and column of its target (its region of
  // interest stops one short): render one larger and crop.
  canvas_.resize(kImageHeight + 1, kImageWidth + 1);
  // The background is warped straight into the simulator's RGBA canvas (vpRGBa is 4 bytes,
  // R G B A): no conversion between the two passes.
  cv::Mat canvas_rgba(static_cast<int>(canvas_.getHeight()), static_cast<int>(canvas_.getWidth()), CV_8UC4,
                      reinterpret_cast<unsigned char *>(canvas_.bitmap));
  const vpHomogeneousMatrix camera_T_world = world_T_camera.inverse();
  // Where the background plane is not seen the view is black.
  cv::warpPerspective(background_rgba_, canvas_rgba,
                      artwork_to_image(camera_, camera_T_world * background_pose(), background_plate_),
                      canvas_rgba.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0, 0));
  // The marker is always in front of the background: drawn last, it needs no z-buffer.
  marker_.setCameraPosition(camera_T_world * world_T_marker);
  marker_.getImage(canvas_, camera_);
}

cv::Mat SceneRenderer::view_rgba() const
{
  const cv::Mat canvas_rgba(static_cast<int>(canvas_.getHeight()), static_cast<int>(canvas_.getWidth()), CV_8UC4,
                            const_cast<unsigned char *>(reinterpret_cast<const unsigned char *>(canvas_.bitmap)));
  return canvas_rgba(cv::Rect(0, 0, kImageWidth, kImageHeight));
}

void SceneRenderer::render(const vpHomogeneousMatrix &world_T_camera, const vpHomogeneousMatrix &world_T_marker,
                           vpImage<vpRGBa> &image, std::uint64_t frame_index)
{
  cv::Mat bgr = render_bgr(world_T_camera, world_T_marker, frame_index);
  vpImageConvert::convert(bgr, image);
}

cv::Mat SceneRenderer::render_bgr(const vpHomogeneousMatrix &world_T_camera,
                                  const vpHomogeneousMatrix &world_T_marker, std::uint64_t frame_index)
{
  render_canvas(world_T_camera, world_T_marker);
  cv::Mat bgr;
  cv::cvtColor(view_rgba(), bgr, cv::COLOR_RGBA2BGR);
  degrade_image(bgr, degradation_, frame_index);
  return bgr;
}

}  // namespace vservo
