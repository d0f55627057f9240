// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/synth/SyntheticScene.h>

#include <algorithm>

namespace vservo {

SyntheticScene::SyntheticScene(const CameraModel &camera, MarkerArtwork artwork, const vpImage<vpRGBa> &background)
    : camera_(camera), artwork_(std::move(artwork)), renderer_(camera_, artwork_.image, background),
      world_T_camera_(synthetic_world_T_camera())
{
}

GroundTruthFrame SyntheticScene::ground_truth(const MarkerView &view, const std::string &frame) const
{
  return exact_ground_truth(frame, artwork_, camera_, camera_T_marker(view, camera_.parameters));
}

double SyntheticScene::projected_half_size(const GroundTruthFrame &truth) const
{
  const double w = artwork_.image.getWidth() - 0.5, h = artwork_.image.getHeight() - 0.5;
  const cv::Point2d corners[4] = {apply_homography(truth.geometry->artwork_to_image, {-0.5, -0.5}),
                                  apply_homography(truth.geometry->artwork_to_image, {w, -0.5}),
                                  apply_homography(truth.geometry->artwork_to_image, {w, h}),
                                  apply_homography(truth.geometry->artwork_to_image, {-0.5, h})};
  double largest = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      largest = std::max(largest, cv::norm(corners[i] - corners[j]));
  return largest / 2.0;
}

SyntheticFrame SyntheticScene::render(const MarkerView &view, const SyntheticConditions &conditions,
                                      std::uint64_t frame_index, const std::string &frame)
{
  SyntheticFrame result;
  result.truth = ground_truth(view, frame);
  const vpHomogeneousMatrix world_T_marker = world_T_camera_ * camera_T_marker(view, camera_.parameters);
  result.image = renderer_.render_bgr(world_T_camera_, world_T_marker, frame_index);
  SyntheticConditions applied = conditions;
  applied.gradient_origin = apply_homography(result.truth.geometry->artwork_to_image,
                                             {(artwork_.image.getWidth() - 1) / 2.0, (artwork_.image.getHeight() - 1) / 2.0});
  applied.gradient_half_length_px = std::max(1.0, projected_half_size(result.truth));
  apply_synthetic_conditions(result.image, applied, frame_index);
  return result;
}

}  // namespace vservo
