// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Detector of the line-grid markers (2a "thinline", 2b "thickline"): dark stripes on a white
// plate whose reference points are crossings of stripe centrelines.
//
// Pipeline: coarse stripes in a downsampled frame (StripeCandidates) -> quadrilaterals of two
// stripe pairs (StripeQuads) -> for each, the four rotations' homographies scored by the
// artwork's appearance (LineGridAppearance), best kept -> each reference stripe refined to
// sub-pixel at full resolution (StripeRefinement), twice, the second time from the first
// pass's homography -> reference points = crossings of the refined centrelines. When that
// finds nothing, the same pipeline runs once more as the robust pass: a coarse search for
// spread-out and shorter lines, thin stripes read by their ink instead of their edges
// (StripeInk.h), occluders tolerated where the model can check the result, and the result
// checked against the model (the other stripes, the other rotations).

#include <optional>
#include <vector>

#include <vservo/features/linegrid/LineGridMarker.h>
#include <vservo/features/linegrid/LineGridParams.h>
#include <vservo/features/MarkerDetector.h>
#include <vservo/features/linegrid/StripeCandidates.h>

namespace vservo {

class GreySampler;
enum class StripeReading;  // StripeInk.h (not a public header)

class LineGridDetector : public MarkerDetector {
public:
  LineGridDetector(LineGridMarker marker, LineGridParams params);

  std::string name() const override { return marker_.name; }
  MarkerDetection detect(const cv::Mat &image) override;
  using MarkerDetector::detect;

  const LineGridMarker &marker() const { return marker_; }
  const LineGridParams &params() const { return params_; }

private:
  /// The coarse hypotheses that pass the appearance test, best first (at most a few).
  std::vector<cv::Matx33d> coarse_homographies(const cv::Mat &grey, const GreySampler &sampler,
                                               StripeReading reading);
  /// The refined homography when refinement succeeds and the result passes the appearance test.
  std::optional<cv::Matx33d> verified_refinement(const GreySampler &sampler, const cv::Matx33d &coarse,
                                                 StripeReading reading) const;
  /// Whether a pass lets occluders hide parts of the marker: the robust pass (ink reading) does,
  /// when the marker has stripes beyond the reference four to check the result against
  /// (other_stripes_agree). The 2b marker has none: there the occluder's tolerance let thin
  /// lines and plate edges pose as the bar.
  bool tolerates_occluders(StripeReading reading) const;
  /// True when every stripe other than the four reference ones, refined on its own from H,
  /// lies within params_.max_model_residual of where H puts it.
  bool other_stripes_agree(const GreySampler &sampler, const cv::Matx33d &H, StripeReading reading) const;
  MarkerDetection detection_from(const cv::Matx33d &H) const;
  /// Sub-pixel reference points from a homography good to about params_.edge_search px.
  std::optional<std::array<cv::Point2d, 4>> refined_points(const GreySampler &sampler, const cv::Matx33d &H,
                                                          StripeReading reading) const;
  /// One refinement pass: the four reference stripes refined, intersected. Each edge is
  /// searched within `search` + `width_share` times the stripe's predicted width, on cuts
  /// `spacing` px apart.
  std::optional<std::array<cv::Point2d, 4>> refinement_pass(const GreySampler &sampler, const cv::Matx33d &H,
                                                           double search, double width_share, double spacing,
                                                           StripeReading reading) const;

  LineGridMarker marker_;
  LineGridParams params_;
  // Per-frame images kept for the next frame (their allocation is not free).
  cv::Mat grey_;
  StripeSearchBuffers search_buffers_;
};

}  // namespace vservo
