// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// One frame's detection as `vservo detect` writes it and `vservo eval` reads it.

#include <array>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include <vservo/features/MarkerDetection.h>

namespace vservo {

enum class DetectionStatus { found, not_found, unreadable };

struct DetectionRecord {
  std::string frame;
  DetectionStatus status = DetectionStatus::not_found;
  /// Detection time; nullopt for an unreadable frame.
  std::optional<double> ms;
  /// Valid when status == found.
  cv::Point2d center;
  std::array<cv::Point2d, 4> points;
  /// Valid when status == found: which points lie in the image, "1101" (inside_mask).
  std::string inside = "1111";
  /// When status == not_found, why (MarkerDetection::reason; may be empty in older files).
  std::string reason;
};

/// The record of a detector's answer for `frame` that took `ms`.
DetectionRecord to_detection_record(const std::string &frame, const MarkerDetection &detection, double ms);

}  // namespace vservo
