// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Marker 3: a textured picture (any planar artwork) found by keypoints, a RANSAC homography
// and a dense sub-pixel alignment.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <vservo/features/texture/KeypointFeatures.h>
#include <vservo/features/MarkerDetector.h>
#include <vservo/features/texture/PlateAlignment.h>
#include <vservo/features/texture/TextureMarkerParams.h>

namespace vservo {

/// Points are the reference image's corners as p1..p4 and its centre (texture_marker::
/// artwork_points, TextureMarkerLayout.h) mapped through the homography. The result carries
/// the reference-to-image homography.
///
/// detect(): keypoints of the frame at params.detection_scale, ratio-test matches to the
/// reference's keypoints (exhaustive, so every run gives the same answer), RANSAC
/// homography, then the sub-pixel alignment of features/PlateAlignment.h and the checks
/// below; when a check fails, the same once more at params.retry_scale with more keypoints,
/// matched to the artwork and then, in turn, to params.retry_tilt_directions views of it
/// tilted by 60 degrees (features/TiltedViews.h); when that fails too, "not found".
///  - at least min_inliers RANSAC inliers and min_inlier_ratio of the matches;
///  - the quadrilateral of p1..p4 convex, orientation preserved (the plate is seen from the
///    front), sides >= min_side_px, angles within [min_angle_deg, 180 - min_angle_deg];
///  - at least min_tracked_fraction of the reference's KLT points agree with the refined
///    homography, their correlation >= min_correlation (photometric check), and the
///    refinement moved no corner further than max_refinement_shift_px from the keypoint estimate;
///  - at least half of the plate in the image (KLT follows the points in view, and the
///    photometric check covers the part in view); then all four points come from the
///    homography, `inside` marking those in the image. A plate that passes every other check
///    but has less in view is "not found" at once: any other pass would find the same plate
///    (the plate leaving the view, the way the closed loop loses the marker, then costs one
///    pass, not the retry and its tilted views).
/// track(): the alignment from the previous homography (track_klt_levels, so it follows tens
/// of pixels of motion), the same checks; falls back to detect() when any fails, except the
/// last (the plate found with less than half in view: not found).
class TextureMarkerDetector : public MarkerDetector {
public:
  /// `reference` is the artwork (BGR or grey, 8-bit). Throws std::invalid_argument when it
  /// has too little texture for the chosen keypoints.
  TextureMarkerDetector(const cv::Mat &reference, const TextureMarkerParams &params = {});

  std::string name() const override { return "texture"; }
  MarkerDetection detect(const cv::Mat &image) override;
  MarkerDetection track(const cv::Mat &image, const MarkerDetection &previous) override;
  using MarkerDetector::detect;

  const TextureMarkerParams &params() const { return params_; }
  cv::Size reference_size() const { return reference_size_; }

private:
  /// The artwork's keypoints, then those of `tilt_directions` tilted views of it.
  std::vector<KeypointSet> artwork_keypoints(const cv::Mat &grey, int tilt_directions) const;
  KeypointSet frame_keypoints(const cv::Mat &grey, double scale, cv::Feature2D &extractor, int max_keypoints);
  std::optional<cv::Matx33d> keypoint_homography(const KeypointSet &frame, double scale,
                                                 const KeypointSet &reference) const;
  /// One attempt's answer; `partly_outside` when the plate passed every check except that
  /// less than half of it lies in the image.
  struct Attempt {
    MarkerDetection detection;
    bool partly_outside = false;
  };
  Attempt aligned_and_verified(const cv::Mat &grey, const KeypointSet &frame, double scale,
                               const KeypointSet &reference);
  Attempt verified(const cv::Mat &grey, const PlateAlignment &alignment) const;

  TextureMarkerParams params_;
  cv::Size reference_size_;
  cv::Ptr<cv::Feature2D> extractor_, retry_extractor_;
  // The artwork's keypoints (both passes), then its tilted views' (the retry only).
  std::vector<KeypointSet> references_;
  PlateReference plate_reference_;
  // Scratch images reused between frames (see AlignmentWorkspace).
  AlignmentWorkspace workspace_;
  cv::Mat grey_buffer_, search_buffer_;
};

/// The default reference artwork: Klimt from visp-images-data.
std::string default_texture_reference();

/// Reads a reference artwork as 8-bit BGR; throws std::runtime_error naming the file.
cv::Mat read_texture_reference(const std::string &path);

}  // namespace vservo
