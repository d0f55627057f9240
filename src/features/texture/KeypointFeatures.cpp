// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/texture/KeypointFeatures.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace vservo {
namespace {

/// Hamming distance of two descriptors of `bytes` bytes; `Words` > 0 fixes the length at
/// compile time (ORB: 4 words of 64 bits), so the loop unrolls.
template <int Words>
inline int hamming(const unsigned char *a, const unsigned char *b, int bytes)
{
  const int words = Words > 0 ? Words : bytes / 8;
  int distance = 0;
  for (int w = 0; w < words; ++w) {
    std::uint64_t x, y;
    std::memcpy(&x, a + 8 * w, 8);
    std::memcpy(&y, b + 8 * w, 8);
    distance += __builtin_popcountll(x ^ y);
  }
  for (int k = 8 * words; k < bytes; ++k)
    distance += __builtin_popcount(static_cast<unsigned>(a[k] ^ b[k]));
  return distance;
}

template <int Words>
inline std::vector<cv::DMatch> hamming_search(const cv::Mat &query, const cv::Mat &reference, double ratio)
{
  std::vector<cv::DMatch> good;
  for (int q = 0; q < query.rows; ++q) {
    const unsigned char *a = query.ptr<unsigned char>(q);
    int best = std::numeric_limits<int>::max(), second = best, best_index = -1;
    for (int r = 0; r < reference.rows; ++r) {
      const int distance = hamming<Words>(a, reference.ptr<unsigned char>(r), query.cols);
      if (distance < best) {
        second = best;
        best = distance;
        best_index = r;
      } else if (distance < second) {
        second = distance;
      }
    }
    if (best_index >= 0 && second != std::numeric_limits<int>::max() && best < ratio * second)
      good.emplace_back(q, best_index, static_cast<float>(best));
  }
  return good;
}

/// Hamming ratio-test matching, all pairs. Written out instead of cv::BFMatcher because
/// Debian's OpenCV is built for the SSE2 baseline, where its Hamming distance counts bits
/// without the popcount instruction, several times slower. target_clones builds a popcount
/// variant and a portable one and picks one at load time by the CPU.
__attribute__((target_clones("popcnt", "default"))) std::vector<cv::DMatch>
hamming_ratio_matches(const cv::Mat &query, const cv::Mat &reference, double ratio)
{
  return query.cols == 32 ? hamming_search<4>(query, reference, ratio) : hamming_search<0>(query, reference, ratio);
}

}  // namespace

cv::Ptr<cv::Feature2D> make_feature_extractor(const std::string &name, int max_keypoints, int levels,
                                              int fast_threshold)
{
  if (name == "orb")
    return cv::ORB::create(max_keypoints, 1.2f, levels, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, fast_threshold);
  if (name == "akaze")
    return cv::AKAZE::create();
  if (name == "sift")
    return cv::SIFT::create(max_keypoints);
  throw std::invalid_argument("unknown keypoint type '" + name + "'; valid: orb, akaze, sift");
}

KeypointSet extract_keypoints(cv::Feature2D &extractor, const cv::Mat &grey, int max_keypoints, const cv::Mat &mask)
{
  KeypointSet set;
  // ORB keeps its strongest keypoints itself, and detect() then compute() would build its
  // image pyramid twice: one call gives the same keypoints and descriptors for less.
  if (dynamic_cast<const cv::ORB *>(&extractor)) {
    extractor.detectAndCompute(grey, mask, set.keypoints, set.descriptors);
    if (static_cast<int>(set.keypoints.size()) <= max_keypoints)
      return set;
    set = KeypointSet();
  }
  extractor.detect(grey, set.keypoints, mask);
  if (static_cast<int>(set.keypoints.size()) > max_keypoints) {
    std::nth_element(set.keypoints.begin(), set.keypoints.begin() + max_keypoints, set.keypoints.end(),
                     [](const cv::KeyPoint &a, const cv::KeyPoint &b) { return a.response > b.response; });
    set.keypoints.resize(static_cast<std::size_t>(max_keypoints));
  }
  extractor.compute(grey, set.keypoints, set.descriptors);
  return set;
}

std::vector<cv::DMatch> ratio_test_matches(const cv::Mat &query, const cv::Mat &reference, double ratio)
{
  if (query.empty() || reference.empty() || query.type() != reference.type() || query.cols != reference.cols)
    return {};
  if (query.type() == CV_8UC1)
    return hamming_ratio_matches(query, reference, ratio);
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_L2).knnMatch(query, reference, knn, 2);
  std::vector<cv::DMatch> good;
  for (const std::vector<cv::DMatch> &pair : knn)
    if (pair.size() == 2 && pair[0].distance < ratio * pair[1].distance)
      good.push_back(pair[0]);
  return good;
}

}  // namespace vservo
