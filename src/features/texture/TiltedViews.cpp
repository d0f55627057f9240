// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/texture/TiltedViews.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vservo {
namespace {

/// Rotation by `angle_deg` about the image centre, shifted so the rotated image fits a
/// canvas of size `canvas` with no part cut off.
cv::Matx23d fitting_rotation(const cv::Size &size, double angle_deg, cv::Size &canvas)
{
  const cv::Point2f centre(0.5f * static_cast<float>(size.width - 1), 0.5f * static_cast<float>(size.height - 1));
  cv::Matx23d r = cv::getRotationMatrix2D(centre, angle_deg, 1.0);
  const double c = std::abs(r(0, 0)), s = std::abs(r(0, 1));
  canvas = cv::Size(static_cast<int>(std::ceil(size.width * c + size.height * s)),
                    static_cast<int>(std::ceil(size.width * s + size.height * c)));
  r(0, 2) += 0.5 * (canvas.width - 1) - centre.x;
  r(1, 2) += 0.5 * (canvas.height - 1) - centre.y;
  return r;
}

}  // namespace

std::vector<KeypointSet> tilted_view_keypoints(const cv::Mat &grey, double tilt, int directions,
                                               cv::Feature2D &extractor, int max_keypoints)
{
  std::vector<KeypointSet> views;
  for (int d = 0; d < directions; ++d) {
    cv::Size canvas;
    const cv::Matx23d rotation = fitting_rotation(grey.size(), 180.0 * d / directions, canvas);
    cv::Mat rotated, view, inside, view_inside;
    cv::warpAffine(grey, rotated, rotation, canvas, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::resize(rotated, view, cv::Size(), 1.0 / tilt, 1.0, cv::INTER_AREA);
    // Keypoints only inside the artwork, off its outline: the replicated border around it is
    // streaks, not artwork.
    cv::warpAffine(cv::Mat(grey.size(), CV_8UC1, cv::Scalar(255)), inside, rotation, canvas, cv::INTER_NEAREST,
                   cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::resize(inside, view_inside, view.size(), 0, 0, cv::INTER_NEAREST);
    cv::erode(view_inside, view_inside, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    KeypointSet set = extract_keypoints(extractor, view, max_keypoints, view_inside);
    // View pixel -> rotated pixel (resize maps pixel centres: x_view = (x + 0.5) / t - 0.5),
    // then the inverse rotation.
    const double sx = static_cast<double>(rotated.cols) / view.cols;
    cv::Matx23d inverse;
    cv::invertAffineTransform(rotation, inverse);
    for (cv::KeyPoint &k : set.keypoints) {
      const double x = (k.pt.x + 0.5) * sx - 0.5, y = k.pt.y;
      k.pt = cv::Point2f(static_cast<float>(inverse(0, 0) * x + inverse(0, 1) * y + inverse(0, 2)),
                         static_cast<float>(inverse(1, 0) * x + inverse(1, 1) * y + inverse(1, 2)));
    }
    views.push_back(std::move(set));
  }
  return views;
}

}  // namespace vservo
