// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/camera/Undistortion.h>

#include <visp3/core/vpMeterPixelConversion.h>

#include <vservo/camera/CameraProjection.h>

namespace vservo {

cv::Point2d undistorted_pixel(const vpCameraParameters &camera, const cv::Point2d &pixel)
{
  if (camera.get_projModel() == vpCameraParameters::perspectiveProjWithoutDistortion)
    return pixel;
  const cv::Point2d normalised = normalised_of(camera, pixel);
  cv::Point2d undistorted;
  vpMeterPixelConversion::convertPointWithoutDistortion(camera, normalised.x, normalised.y, undistorted.x,
                                                        undistorted.y);
  return undistorted;
}

}  // namespace vservo
