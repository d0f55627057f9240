// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Parameters of the textured-picture detector (marker 3). The defaults serve every real
// sequence; data/config/texture.yml lists them.

#include <string>

#include <vservo/core/ParameterFile.h>

namespace vservo {

struct TextureMarkerParams {
  /// The reference artwork (any image; its pixel grid is the artwork coordinate system and
  /// its corners and centre are the reference points). Empty: the project's default texture,
  /// Klimt from visp-images-data.
  std::string reference;

  /// Keypoints and descriptors: "orb" (default, fastest; docs/texture_marker.md compares them),
  /// "akaze" or "sift".
  std::string features = "orb";
  /// The frame is searched for keypoints at this scale (0.5: 512 x 384 for a 1024 x 768
  /// frame); the homography is refined at full resolution afterwards, so this costs no accuracy.
  double detection_scale = 0.5;
  /// When nothing is found at detection_scale, search once more at this scale with
  /// retry_keypoints and a lower corner threshold (hard views: clutter that takes most of
  /// the frame's keypoints, dark or hazy plates, strong tilt, small plates). 0: no retry.
  /// Costs time on frames without the marker.
  double retry_scale = 0.75;
  /// Keypoints kept in the frame (at detection_scale), in the retry and on the reference
  /// artwork.
  int frame_keypoints = 1000;
  int retry_keypoints = 3000;
  int reference_keypoints = 1000;
  /// The retry also matches the frame to views of the artwork tilted by 60 degrees (ASIFT's
  /// idea: ORB is not affine-invariant, and fails beyond about 50 degrees), this many tilt
  /// directions 180 / n degrees apart. 0: the artwork only. Costs construction time and,
  /// on frames where the retry fails, one matching per view.
  int retry_tilt_directions = 4;
  /// The artwork is resampled to this many pixels along its longer side before its keypoints
  /// are extracted (its own resolution still serves the sub-pixel alignment). The plate sizes
  /// in frame pixels that are found with it: docs/texture_marker.md (`vservo sensitivity
  /// --marker texture`).
  double reference_side_px = 250.0;
  /// Lowe's ratio test: best / second-best descriptor distance must be below this.
  double ratio = 0.8;

  /// RANSAC inlier threshold in full-resolution frame pixels.
  double ransac_threshold_px = 4.0;
  /// A homography needs this many RANSAC inliers and this fraction of the matches that
  /// passed the ratio test.
  int min_inliers = 12;
  double min_inlier_ratio = 0.2;

  /// Sub-pixel refinement (features/PlateAlignment.h): KLT of reference points against the
  /// frame warped into the artwork grid, homography re-fitted. Pyramid levels of KLT after
  /// keypoint detection (estimate off by a few pixels) and when tracking (the previous
  /// frame's homography; a fast move shifts the plate by tens of pixels).
  int detect_klt_levels = 3;
  int track_klt_levels = 4;
  /// Fraction of the reference points that KLT must follow and that must agree with the
  /// re-fitted homography.
  double min_tracked_fraction = 0.5;
  /// Photometric check: normalised cross-correlation of the locally contrast-normalised
  /// reference and frame under the final homography (1 = identical, a wrong homography about
  /// 0). Noise and uneven light lower it on a right one: the threshold sits below what the
  /// hard synthetic sequence (data/sequences/texture_hard.yml) needs.
  double min_correlation = 0.4;
  /// The refined corners may move at most this far from the keypoint estimate (pixels).
  double max_refinement_shift_px = 30.0;

  /// Shape check: the marker's quadrilateral must be convex with every side at least this
  /// long (pixels) and every interior angle within [min_angle_deg, 180 - min_angle_deg].
  double min_side_px = 24.0;
  double min_angle_deg = 25.0;
};

/// Reads a cv::FileStorage YAML file, then applies `overrides` (command-line settings by
/// parameter name). Keys not given keep their defaults. Throws std::runtime_error naming the
/// file (or the override) and the key.
TextureMarkerParams load_texture_marker_params(const std::string &path, const ParameterOverrides &overrides = {});

/// Field-by-field equality (used to check that the shipped YAML matches the defaults).
bool operator==(const TextureMarkerParams &a, const TextureMarkerParams &b);

/// Throws std::invalid_argument naming the first inconsistent field.
void validate(const TextureMarkerParams &params);

/// The valid values of `features`.
const char *texture_feature_names();

}  // namespace vservo
