#include "features/KeypointFeatures.h"

#include <algorithm>
#include <stdexcept>

#include <opencv2/flann.hpp>

namespace vservo {

cv::Ptr<cv::Feature2D> make_feature_extractor(const std::string &name, int max_keypoints, int levels)
{
  if (name == "orb") {
    // FAST threshold 12 instead of 20: the printed picture is low-contrast in its bright
    // parts, and more candidates let the Harris ranking pick the best spread.
    return cv::ORB::create(max_keypoints, 1.2f, levels, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 12);
  }
  if (name == "akaze")
    return cv::AKAZE::create();
  if (name == "sift")
    return cv::SIFT::create(max_keypoints);
  throw std::invalid_argument("unknown keypoint type '" + name + "'; valid: orb, akaze, sift");
}

KeypointSet extract_keypoints(cv::Feature2D &extractor, const cv::Mat &grey, int max_keypoints)
{
  KeypointSet set;
  extractor.detect(grey, set.keypoints);
  if (static_cast<int>(set.keypoints.size()) > max_keypoints) {
    std::nth_element(set.keypoints.begin(), set.keypoints.begin() + max_keypoints, set.keypoints.end(),
                     [](const cv::KeyPoint &a, const cv::KeyPoint &b) { return a.response > b.response; });
    set.keypoints.resize(static_cast<std::size_t>(max_keypoints));
  }
  extractor.compute(grey, set.keypoints, set.descriptors);
  return set;
}

DescriptorIndex::DescriptorIndex(const cv::Mat &reference_descriptors) : descriptor_type_(reference_descriptors.type())
{
  if (descriptor_type_ == CV_8U)
    // 6 tables of 12-bit keys, probing neighbouring buckets: nearly all true nearest
    // neighbours of 256-bit ORB descriptors, at a fraction of brute force.
    matcher_ = cv::makePtr<cv::FlannBasedMatcher>(cv::makePtr<cv::flann::LshIndexParams>(6, 12, 1),
                                                  cv::makePtr<cv::flann::SearchParams>(32));
  else
    matcher_ = cv::makePtr<cv::FlannBasedMatcher>(cv::makePtr<cv::flann::KDTreeIndexParams>(4),
                                                  cv::makePtr<cv::flann::SearchParams>(32));
  matcher_->add(std::vector<cv::Mat>{reference_descriptors});
  matcher_->train();
}

std::vector<cv::DMatch> DescriptorIndex::ratio_test_matches(const cv::Mat &query, double ratio) const
{
  std::vector<cv::DMatch> good;
  if (query.empty() || query.type() != descriptor_type_)
    return good;
  std::vector<std::vector<cv::DMatch>> knn;
  matcher_->knnMatch(query, knn, 2);
  for (const std::vector<cv::DMatch> &pair : knn)
    if (pair.size() == 2 && pair[0].distance < ratio * pair[1].distance)
      good.push_back(pair[0]);
  return good;
}

}  // namespace vservo
