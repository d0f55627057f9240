// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The simulated camera's view: the marker plate, rendered with ViSP's vpImageSimulator, in
// front of an unbounded background plane, by the camera handed in (a distortion-free pinhole,
// at its image size). The background is one plane, so it is drawn through its exact
// homography with cv::warpPerspective (the same perspective-correct bilinear mapping as
// vpImageSimulator's, without casting a ray per pixel; BM_SceneRender of `make bench` times
// the render), except under the marker. Its texture repeats, mirrored, over the whole plane:
// the plane fills every view whose rays all meet it, i.e. every view with the camera's axis
// within 90 degrees minus the image diagonal's half-angle of the plane's normal (52 degrees
// for the course camera, whose half-angle is 37.9 degrees). vpImageSimulator reads artworks
// of up to 256 px a side from a copy pre-sampled 16x finer with its nearest-texel lookup: its
// bilinear image to within 1/32 artwork pixel in sampling position, at less cost.

#include <cstdint>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>
#include <visp3/robot/vpImageSimulator.h>

#include <vservo/camera/CameraModel.h>
#include <vservo/sim/ImageDegradation.h>
#include <vservo/sim/PlateGeometry.h>

namespace vservo {

/// The part of the background plane (metres, centred on background_pose()) the texture is
/// stretched over once; mirrored copies of it cover the rest of the plane.
constexpr double kBackgroundTileWidthM = 6.0;
constexpr double kBackgroundTileHeightM = 4.8;

class SceneRenderer {
public:
  /// Views of `camera` (check_pinhole_camera: throws std::invalid_argument for a distortion
  /// or no image size). `marker_artwork` is stretched over the 0.25 m marker plate,
  /// `background` over a kBackgroundTileWidthM x kBackgroundTileHeightM tile of the
  /// background plane at background_pose().
  SceneRenderer(const CameraModel &camera, const vpImage<vpRGBa> &marker_artwork, const vpImage<vpRGBa> &background,
                const ImageDegradation &degradation = {});

  /// The view of a camera at `world_T_camera` with the marker frame at `world_T_marker`.
  /// `frame_index` selects the frame's sensor noise (when noise is enabled).
  void render(const vpHomogeneousMatrix &world_T_camera, const vpHomogeneousMatrix &world_T_marker,
              vpImage<vpRGBa> &image, std::uint64_t frame_index = 0);
  /// The same view as 8-bit BGR (what the detectors take).
  cv::Mat render_bgr(const vpHomogeneousMatrix &world_T_camera, const vpHomogeneousMatrix &world_T_marker,
                     std::uint64_t frame_index = 0);

  /// Pixels of the last rendered view that neither the background nor the marker painted
  /// (left black): those looking past the background plane's horizon, 0 while the plane is
  /// seen in every direction of the view.
  int unpainted_pixels() const { return unpainted_pixels_; }

  const Plate &marker_plate() const { return marker_plate_; }
  const vpCameraParameters &camera() const { return camera_.parameters; }
  const cv::Size &image_size() const { return camera_.image_size; }

private:
  /// Draws background and marker into canvas_.
  void render_canvas(const vpHomogeneousMatrix &world_T_camera, const vpHomogeneousMatrix &world_T_marker);
  /// The view's part of canvas_ (the camera's image size), as an RGBA header on its pixels.
  cv::Mat view_rgba() const;

  CameraModel camera_;
  Plate marker_plate_;
  ImageDegradation degradation_;
  vpImageSimulator marker_;
  cv::Mat background_rgba_;  ///< CV_8UC4 in vpRGBa's byte order
  Plate background_plate_;
  vpImage<vpRGBa> canvas_;   ///< one row and column larger than the view, reused
  int unpainted_pixels_ = 0;
};

}  // namespace vservo
