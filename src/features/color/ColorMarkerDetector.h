#pragma once
// Marker 1: one red and three blue discs on a green plate.

#include <vservo/features/color/ColorMarkerParams.h>
#include <vservo/features/MarkerDetector.h>

namespace vservo {

/// Finds the four discs by a subsampled colour scan, verifies them as a marker, and measures
/// their centres to sub-pixel accuracy at full resolution around each disc only. Points are
/// the projected circle centres p1 (red) .. p4, clockwise, as in the ground-truth README; the
/// result carries the artwork-to-image homography.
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
