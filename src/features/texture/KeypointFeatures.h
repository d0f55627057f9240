// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Keypoint detectors/descriptors by name and exhaustive descriptor matching with Lowe's ratio test.

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace vservo {

/// "orb", "akaze" or "sift" (OpenCV 4.6 features2d). `max_keypoints` bounds ORB and SIFT
/// (AKAZE has no such setting: extract_keypoints keeps its strongest); `levels` (pyramid
/// depth, scale factor 1.2 per level) and `fast_threshold` (corner contrast, grey levels) are
/// ORB's, ignored by the others. Throws std::invalid_argument for another name.
cv::Ptr<cv::Feature2D> make_feature_extractor(const std::string &name, int max_keypoints, int levels = 8,
                                              int fast_threshold = 20);

/// Keypoints and descriptors of one image, the strongest `max_keypoints`; only where `mask`
/// (8-bit, the image's size) is non-zero when one is given.
struct KeypointSet {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};
KeypointSet extract_keypoints(cv::Feature2D &extractor, const cv::Mat &grey, int max_keypoints,
                              const cv::Mat &mask = cv::Mat());

/// For every row of `query` its nearest row of `reference` (queryIdx, trainIdx), kept when
/// the nearest is closer than `ratio` times the second nearest. Exhaustive search, so the
/// answer is exact and the same on every run (FLANN's LSH tables and k-d trees are drawn
/// from OpenCV's global random generator, so they differed with what ran before them).
/// Binary descriptors (CV_8U: ORB, AKAZE) by Hamming distance, float ones (SIFT) by L2.
/// Empty when the types differ or either set is empty.
std::vector<cv::DMatch> ratio_test_matches(const cv::Mat &query, const cv::Mat &reference, double ratio);

}  // namespace vservo
