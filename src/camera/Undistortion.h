// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A pixel with the lens distortion removed: where the distortion-free camera with the same px,
// py, u0, v0 would see it. The pose code and the undistorted columns of
// `vservo detect --calibration` work on these.

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>

namespace vservo {

/// u' = u0 + px x, v' = v0 + py y with (x, y) = vpPixelMeterConversion::convertPoint(camera,
/// u, v): for perspectiveProjWithDistortion x = (u - u0)(1 + kdu r^2) / px with
/// r^2 = ((u - u0)/px)^2 + ((v - v0)/py)^2. A camera without distortion returns `pixel` as it is.
cv::Point2d undistorted_pixel(const vpCameraParameters &camera, const cv::Point2d &pixel);

}  // namespace vservo
