// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// What a marker detector answers for one image.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpImagePoint.h>

namespace vservo {

/// Why a detector answered "not found": one word of this list, the `reason` column of the
/// detections CSV.
namespace not_found_reason {
/// Nothing in the image looks like the marker.
inline const char *const kNoCandidate = "no-candidate";
/// The image is of a type the detector cannot read (a grey image for the colour marker).
inline const char *const kImageType = "image-type";
/// A candidate whose features do not fit the marker's geometry (one homography, one pose).
inline const char *const kModelResidual = "model-residual";
/// A candidate whose image does not look like the marker where the fitted model puts it.
inline const char *const kAppearance = "appearance";
/// The fitted plate has less than half of its area in the image.
inline const char *const kOutOfView = "out-of-view";
}  // namespace not_found_reason

/// The marker's reference points in the fixed order of its definition (p1..p4 for the
/// course markers, see the ground-truth README), with sub-pixel coordinates in the
/// OpenCV/ViSP convention: (0,0) is the centre of the top-left pixel, u right, v down.
/// A found marker has all four points, from its fitted model: a point may lie outside the
/// image when the plate is partly out of view (at least half of it is in), and `inside`
/// says which lie in the image. "Not found" is a valid answer: then `found` is false,
/// `points` is empty and `reason` says why.
struct MarkerDetection {
  bool found = false;
  std::vector<vpImagePoint> points;
  vpImagePoint center;
  /// Artwork pixel coordinates -> image pixels, where the method yields one.
  std::optional<cv::Matx33d> artwork_to_image;
  /// inside[k]: points[k] lies in the image (0 <= u <= width - 1, 0 <= v <= height - 1);
  /// a detector that reports only plates wholly in view may leave it as it is.
  std::array<bool, 4> inside{true, true, true, true};
  /// Empty when found; else one of not_found_reason.
  std::string reason;

  static MarkerDetection not_found(const char *why = not_found_reason::kNoCandidate);
};

/// A found detection of the four `points` (u = x, v = y) and `centre`, with `inside` set for
/// an image of `image_size`.
MarkerDetection found_detection(const std::array<cv::Point2d, 4> &points, const cv::Point2d &centre,
                                const std::optional<cv::Matx33d> &artwork_to_image, const cv::Size &image_size);

/// Whether `p` is finite and lies in an image of `size` (pixel centres 0..size - 1).
bool in_image(const cv::Point2d &p, const cv::Size &size);

/// A plate is reported only with at least this share of its area in the image (the rest of its
/// points then come from the fitted model).
constexpr double kMinPlateShareInView = 0.5;

/// The share (0..1) of the convex quadrilateral `corners` (image pixels, in order) that lies in
/// an image of `size` (pixel edges -0.5..size - 0.5); 0 for a degenerate one.
double share_in_image(const std::vector<cv::Point2f> &corners, const cv::Size &size);

/// `inside` recomputed for an image of `image_size` (after the points moved to another frame).
void update_inside(MarkerDetection &detection, const cv::Size &image_size);

/// "1101": one character per point, 1 for a point in the image; empty when not found.
std::string inside_mask(const MarkerDetection &detection);

}  // namespace vservo
