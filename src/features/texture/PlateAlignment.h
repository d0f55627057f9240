// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Sub-pixel homography of a planar reference picture in a frame, from an estimate a few
// pixels off (RANSAC on keypoints, or the previous frame's answer when tracking).
//
// The frame is warped into the reference's pixel grid with the estimate; both images are
// normalised for local brightness and contrast (the plate is lit unevenly, the printed
// picture is not the file's colours); pyramidal KLT (cv::calcOpticalFlowPyrLK) measures
// where each of a few hundred well-textured reference points lies in the warped frame;
// the homography is re-fitted to those correspondences (RANSAC, then Levenberg-Marquardt on
// the inliers). Two rounds: the second starts from the first's result, so KLT works on
// nearly aligned images. The photometric check is the normalised cross-correlation of the
// reference and the frame warped with the final homography.

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo {

/// The reference prepared once per resolution level (level k: 1/2^k of the artwork).
struct PlateReference {
  struct Level {
    double scale = 1.0;               ///< level pixels per artwork pixel
    cv::Mat normalised;               ///< CV_8UC1, local contrast normalised
    std::vector<cv::Point2f> points;  ///< well-textured points, level pixels
    std::vector<cv::Point2f> artwork_points;  ///< the same points in artwork pixels
    int margin = 0;                   ///< pixels of the padded grid beyond each edge
    std::vector<cv::Mat> padded_pyramid;  ///< KLT pyramid of `normalised` padded by `margin`
    std::vector<cv::Mat> pyramid;         ///< KLT pyramid of `normalised`
  };
  cv::Size artwork_size;
  std::vector<Level> levels;
};
PlateReference make_plate_reference(const cv::Mat &reference_grey);

constexpr int kMaxKltLevels = 5;

struct AlignmentSettings {
  /// Pyramid levels of KLT in the first round (at most kMaxKltLevels): motion up to about
  /// 2^levels * 7 px is followed.
  int klt_levels = 3;
  /// Fraction of the reference points in the frame that must be tracked and agree with the homography.
  double min_inlier_fraction = 0.5;
  /// Reference levels coarser than the plate's size in the frame asks for: a blurred frame
  /// matches a coarser, smoother reference, whose KLT windows also span more of the plate.
  int coarser_levels = 0;
};

struct PlateAlignment {
  cv::Matx33d artwork_to_image;  ///< reference pixels -> frame pixels
  double correlation = 0.0;      ///< NCC of reference and warped frame, in [-1, 1]
  int inliers = 0;               ///< points that agree with the final homography
};

/// Scratch images reused from call to call: on the project's machines fresh pages for every
/// frame's buffers cost more than the arithmetic on them.
struct AlignmentWorkspace {
  /// One set per round: the two rounds work on grids of different sizes.
  struct Round {
    cv::Mat warped, mean, centred, squared, deviation, ratio, frame_on_grid;
    std::vector<cv::Mat> pyramid;
  };
  Round coarse, fine;
};

/// Only the points that `initial` puts in the frame are followed, and the photometric check
/// covers the part of the plate in the frame. nullopt when fewer than 40 % of the points are
/// in the frame, or too few of them could be tracked or agree with one homography.
std::optional<PlateAlignment> align_plate(const cv::Mat &frame_grey, const PlateReference &reference,
                                          const cv::Matx33d &initial, const AlignmentSettings &settings,
                                          AlignmentWorkspace &workspace);

/// The homography from the pixels of an image to those of its cv::resize by `scale`
/// ((0,0) is the centre of the top-left pixel; pixel edges scale, centres shift).
cv::Matx33d resize_scaling(double scale);

}  // namespace vservo
