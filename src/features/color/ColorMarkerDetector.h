// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Marker 1: one red and three blue discs on a green plate.

#include <vservo/features/color/ColorMarkerParams.h>
#include <vservo/features/MarkerDetector.h>

namespace vservo {

/// Finds the four discs by a subsampled colour scan, verifies them as a marker, and measures
/// their centres to sub-pixel accuracy at full resolution around each disc only. Points are
/// the projected circle centres p1 (red) .. p4, clockwise, as in the ground-truth README; the
/// result carries the artwork-to-image homography.
///
/// Every answer is checked against the marker's model before it is reported: each of four
/// discs must lie where the other three put it (ColorMarkerModel.h), and the image must show
/// the artwork's colours where the homography puts them (an occluder's colour counts for
/// nothing, another marker colour against). When no four discs pass, any three that do give
/// the homography (a disc hidden, or outside the image); a disc that disagrees is left out,
/// never averaged in. All four points come from the fitted homography, also those outside
/// the image when at least half of the plate is in it; less in view is "not found".
class ColorMarkerDetector : public MarkerDetector {
public:
  explicit ColorMarkerDetector(const ColorMarkerParams &params = {});

  std::string name() const override { return "color"; }
  /// `image` must be BGR (CV_8UC3); a grey image has no colour marker: not found.
  MarkerDetection detect(const cv::Mat &image) override;
  using MarkerDetector::detect;

  const ColorMarkerParams &params() const { return params_; }

private:
  ColorMarkerParams params_;
};

}  // namespace vservo
