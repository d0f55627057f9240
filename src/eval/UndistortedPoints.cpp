// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/eval/UndistortedPoints.h>

#include <vservo/camera/Undistortion.h>

namespace vservo {

DetectionRecord undistorted_record(const DetectionRecord &record, const vpCameraParameters &camera)
{
  DetectionRecord out = record;
  if (record.status != DetectionStatus::found)
    return out;
  out.center = undistorted_pixel(camera, record.center);
  for (cv::Point2d &p : out.points)
    p = undistorted_pixel(camera, p);
  return out;
}

}  // namespace vservo
