// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/eval/DetectionRecord.h>

namespace vservo {

DetectionRecord to_detection_record(const std::string &frame, const MarkerDetection &detection, double ms)
{
  DetectionRecord r;
  r.frame = frame;
  r.ms = ms;
  r.status = detection.found && detection.points.size() == 4 ? DetectionStatus::found : DetectionStatus::not_found;
  if (r.status == DetectionStatus::found) {
    r.center = cv::Point2d(detection.center.get_u(), detection.center.get_v());
    for (std::size_t k = 0; k < 4; ++k)
      r.points[k] = cv::Point2d(detection.points[k].get_u(), detection.points[k].get_v());
    r.inside = inside_mask(detection);
  } else {
    r.reason = detection.reason;
  }
  return r;
}

}  // namespace vservo
