// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/texture/TextureMarkerParams.h>

#include <sstream>
#include <stdexcept>

namespace vservo {
namespace {

template <class Params, class Visitor>
void for_each_field(Params &p, Visitor &&visit)
{
  visit("reference", p.reference);
  visit("features", p.features);
  visit("detection_scale", p.detection_scale);
  visit("retry_scale", p.retry_scale);
  visit("frame_keypoints", p.frame_keypoints);
  visit("retry_keypoints", p.retry_keypoints);
  visit("reference_keypoints", p.reference_keypoints);
  visit("retry_tilt_directions", p.retry_tilt_directions);
  visit("reference_side_px", p.reference_side_px);
  visit("ratio", p.ratio);
  visit("ransac_threshold_px", p.ransac_threshold_px);
  visit("min_inliers", p.min_inliers);
  visit("min_inlier_ratio", p.min_inlier_ratio);
  visit("detect_klt_levels", p.detect_klt_levels);
  visit("track_klt_levels", p.track_klt_levels);
  visit("min_tracked_fraction", p.min_tracked_fraction);
  visit("min_correlation", p.min_correlation);
  visit("max_refinement_shift_px", p.max_refinement_shift_px);
  visit("min_side_px", p.min_side_px);
  visit("min_angle_deg", p.min_angle_deg);
}

void require(bool condition, const std::string &what)
{
  if (!condition)
    throw std::invalid_argument(what);
}

const auto kVisitAll = [](auto &params, auto &&visit) { for_each_field(params, visit); };

}  // namespace

const char *texture_feature_names() { return "orb, akaze, sift"; }

void validate(const TextureMarkerParams &p)
{
  require(p.features == "orb" || p.features == "akaze" || p.features == "sift",
          "features must be one of " + std::string(texture_feature_names()) + ", got '" + p.features + "'");
  require(p.detection_scale > 0.1 && p.detection_scale <= 1.0, "detection_scale must lie in (0.1, 1]");
  require(p.retry_scale == 0.0 || (p.retry_scale > 0.1 && p.retry_scale <= 1.0),
          "retry_scale must be 0 (no retry) or lie in (0.1, 1]");
  // More keypoints than pixels of a large frame only exhausts memory (std::bad_alloc in OpenCV).
  const auto keypoints_valid = [](int n) { return n >= 50 && n <= 100000; };
  require(keypoints_valid(p.frame_keypoints) && keypoints_valid(p.retry_keypoints) &&
              keypoints_valid(p.reference_keypoints),
          "frame_keypoints, retry_keypoints and reference_keypoints must lie in 50..100000");
  require(p.retry_tilt_directions >= 0 && p.retry_tilt_directions <= 16, "retry_tilt_directions must be 0..16");
  require(p.reference_side_px >= 64.0 && p.reference_side_px <= 2000.0, "reference_side_px must lie in [64, 2000]");
  require(p.ratio > 0.0 && p.ratio < 1.0, "ratio must lie in (0, 1)");
  require(p.ransac_threshold_px > 0.0, "ransac_threshold_px must be > 0");
  require(p.min_inliers >= 4, "min_inliers must be >= 4 (a homography needs 4 points)");
  require(p.min_inlier_ratio >= 0.0 && p.min_inlier_ratio <= 1.0, "min_inlier_ratio must lie in [0, 1]");
  require(p.detect_klt_levels >= 0 && p.detect_klt_levels <= 6 && p.track_klt_levels >= 0 && p.track_klt_levels <= 6,
          "detect_klt_levels and track_klt_levels must be 0..6");
  require(p.min_tracked_fraction > 0.0 && p.min_tracked_fraction <= 1.0, "min_tracked_fraction must lie in (0, 1]");
  require(p.min_correlation > 0.0 && p.min_correlation < 1.0, "min_correlation must lie in (0, 1)");
  require(p.max_refinement_shift_px > 0.0, "max_refinement_shift_px must be > 0");
  require(p.min_side_px > 0.0, "min_side_px must be > 0");
  require(p.min_angle_deg > 0.0 && p.min_angle_deg < 90.0, "min_angle_deg must lie in (0, 90)");
}

TextureMarkerParams load_texture_marker_params(const std::string &path, const ParameterOverrides &overrides)
{
  return load_parameters(TextureMarkerParams{}, path, "texture-marker config", "texture marker", overrides, kVisitAll,
                         [](const TextureMarkerParams &p) { validate(p); });
}

bool operator==(const TextureMarkerParams &a, const TextureMarkerParams &b) { return same_parameters(a, b, kVisitAll); }

}  // namespace vservo
