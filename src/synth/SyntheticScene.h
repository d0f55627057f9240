// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Renders synthetic frames of one marker with their exact ground truth: the scene renderer
// (marker plate + background plane, vpImageSimulator) seen from a fixed camera, the marker
// placed by a MarkerView, then the frame's imaging conditions.

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include <vservo/io/GroundTruth.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/SceneRenderer.h>
#include <vservo/synth/SyntheticDegradations.h>
#include <vservo/synth/SyntheticView.h>

namespace vservo {

struct SyntheticFrame {
  cv::Mat image;  ///< 8-bit BGR, the camera's image size
  GroundTruthFrame truth;
};

class SyntheticScene {
public:
  /// Frames of `camera` (a distortion-free pinhole, see SceneRenderer).
  SyntheticScene(const CameraModel &camera, MarkerArtwork artwork, const vpImage<vpRGBa> &background);

  /// The exact ground truth of `view` (nothing is rendered).
  GroundTruthFrame ground_truth(const MarkerView &view, const std::string &frame) const;

  /// Renders `view` under `conditions`; `frame_index` selects the sensor noise. The
  /// illumination gradient is centred on the marker's projected centre and scaled by its
  /// projected half-size (conditions.gradient_origin / gradient_half_length_px are replaced).
  SyntheticFrame render(const MarkerView &view, const SyntheticConditions &conditions, std::uint64_t frame_index,
                        const std::string &frame);

  const MarkerArtwork &artwork() const { return artwork_; }
  const CameraModel &camera() const { return camera_; }

  /// Half the largest distance between the projected plate's corners (px): the marker's size in the image.
  double projected_half_size(const GroundTruthFrame &truth) const;

private:
  CameraModel camera_;
  MarkerArtwork artwork_;
  SceneRenderer renderer_;
  vpHomogeneousMatrix world_T_camera_;
};

}  // namespace vservo
