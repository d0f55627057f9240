#pragma once
// What a marker detector answers for one image.

#include <optional>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpImagePoint.h>

namespace vservo {

/// The marker's reference points in the fixed order of its definition (p1..p4 for the
/// course markers, see the ground-truth README), with sub-pixel coordinates in the
/// OpenCV/ViSP convention: (0,0) is the centre of the top-left pixel, u right, v down.
/// "Not found" is a valid answer: then `found` is false and `points` is empty.
struct MarkerDetection {
  bool found = false;
  std::vector<vpImagePoint> points;
  vpImagePoint center;
  /// Artwork pixel coordinates -> image pixels, where the method yields one.
  std::optional<cv::Matx33d> artwork_to_image;

  static MarkerDetection not_found() { return {}; }
};

}  // namespace vservo
