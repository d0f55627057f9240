// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The interface every marker detector implements: image in, MarkerDetection out.

#include <string>

#include <opencv2/core.hpp>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <vservo/features/MarkerDetection.h>

namespace vservo {

class MarkerDetector {
public:
  virtual ~MarkerDetector() = default;

  /// The marker's name as used on the command line (color, thinline, ...).
  virtual std::string name() const = 0;

  /// Searches the whole frame. `image` is 8-bit BGR (CV_8UC3) or grey (CV_8UC1) of any size;
  /// the detector never reports non-finite coordinates, nor a point outside the image unless
  /// at least half of the plate is in it (MarkerDetection::inside says which points are).
  /// Every detection is checked against the marker's model before it is reported; one that
  /// fails is "not found" with the reason.
  virtual MarkerDetection detect(const cv::Mat &image) = 0;

  /// Tracking mode: uses the previous answer to search a region around it first and
  /// falls back to the whole frame. The default searches the previous marker's bounding box
  /// grown by `kTrackingMargin` and falls back to detect(), also when the region's answer has
  /// a point outside the region but inside the frame (the frame shows more of the plate).
  virtual MarkerDetection track(const cv::Mat &image, const MarkerDetection &previous);

  MarkerDetection detect(const vpImage<vpRGBa> &image);

  /// How much the search region of track() extends beyond the previous marker, as a
  /// fraction of the previous marker's size.
  static constexpr double kTrackingMargin = 0.6;

protected:
  /// detect() on the previous marker's bounding box grown by kTrackingMargin only (shifted
  /// back to image coordinates); not found when there is no previous marker or no such region.
  MarkerDetection search_around(const cv::Mat &image, const MarkerDetection &previous);
};

}  // namespace vservo
