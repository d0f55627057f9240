#pragma once
// Keypoint detectors/descriptors by name and descriptor matching with Lowe's ratio test.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace vservo {

/// "orb", "akaze" or "sift" (OpenCV 4.6 features2d). `max_keypoints` bounds ORB and SIFT
/// (AKAZE has no such setting: extract_keypoints keeps its strongest); `levels` is ORB's
/// pyramid depth (scale factor 1.2 per level), ignored by the others.
/// Throws std::invalid_argument for another name.
cv::Ptr<cv::Feature2D> make_feature_extractor(const std::string &name, int max_keypoints, int levels = 8);

/// Keypoints and descriptors of one image, the strongest `max_keypoints`.
struct KeypointSet {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};
KeypointSet extract_keypoints(cv::Feature2D &extractor, const cv::Mat &grey, int max_keypoints);

/// The reference descriptors indexed once for approximate nearest-neighbour search (FLANN:
/// LSH for binary descriptors, randomised k-d trees for SIFT). Brute force is 5-10x slower
/// here: Debian's OpenCV is built for the SSE2 baseline, and its Hamming distance runs
/// without the popcount instruction.
class DescriptorIndex {
public:
  explicit DescriptorIndex(const cv::Mat &reference_descriptors);

  /// For every query descriptor its nearest reference descriptor (queryIdx: row of `query`,
  /// trainIdx: row of the reference), kept when the nearest is closer than `ratio` times the
  /// second nearest.
  std::vector<cv::DMatch> ratio_test_matches(const cv::Mat &query, double ratio) const;

private:
  cv::Ptr<cv::DescriptorMatcher> matcher_;
  int descriptor_type_ = -1;
};

}  // namespace vservo
