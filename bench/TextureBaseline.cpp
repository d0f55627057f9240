// SPDX-License-Identifier: GPL-2.0-or-later
#include "TextureBaseline.h"

#include <algorithm>
#include <memory>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace vservo::bench {
namespace {

struct Reference {
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  cv::Size size;
};

MarkerDetection detect(const Reference &reference, const cv::Mat &image)
{
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  reference.sift->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
  if (descriptors.rows < 4)
    return MarkerDetection::not_found();
  cv::FlannBasedMatcher matcher;
  std::vector<cv::DMatch> matches;
  matcher.match(reference.descriptors, descriptors, matches);
  double smallest = 1e30;
  for (const cv::DMatch &m : matches)
    smallest = std::min(smallest, static_cast<double>(m.distance));
  std::vector<cv::Point2f> from, to;
  for (const cv::DMatch &m : matches) {
    if (m.distance <= 3.0 * smallest) {
      from.push_back(reference.keypoints[static_cast<std::size_t>(m.queryIdx)].pt);
      to.push_back(keypoints[static_cast<std::size_t>(m.trainIdx)].pt);
    }
  }
  if (from.size() < 4)
    return MarkerDetection::not_found();
  const cv::Mat h = cv::findHomography(from, to, cv::RANSAC, 3.0);
  if (h.empty())
    return MarkerDetection::not_found();
  const double w = reference.size.width, ht = reference.size.height;
  std::vector<cv::Point2d> points{{0, 0}, {w, 0}, {w, ht}, {0, ht}, {w / 2, ht / 2}};
  cv::perspectiveTransform(points, points, h);
  MarkerDetection detection;
  detection.found = true;
  for (int k = 0; k < 4; ++k)
    detection.points.emplace_back(points[k].y, points[k].x);
  detection.center = vpImagePoint(points[4].y, points[4].x);
  detection.artwork_to_image = cv::Matx33d(h);
  return detection;
}

}  // namespace

std::function<MarkerDetection(const cv::Mat &)> classical_texture_baseline(const cv::Mat &reference_image)
{
  auto reference = std::make_shared<Reference>();
  cv::Mat grey;
  cv::cvtColor(reference_image, grey, cv::COLOR_BGR2GRAY);
  reference->sift->detectAndCompute(grey, cv::noArray(), reference->keypoints, reference->descriptors);
  reference->size = grey.size();
  return [reference](const cv::Mat &image) { return detect(*reference, image); };
}

}  // namespace vservo::bench
