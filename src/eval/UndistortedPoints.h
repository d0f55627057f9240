// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A detection record with the lens distortion removed from its points (camera/Undistortion.h),
// for the undistorted columns of `vservo detect --calibration`.

#include <visp3/core/vpCameraParameters.h>

#include <vservo/eval/DetectionRecord.h>

namespace vservo {

/// The record with its centre and points undistorted (unchanged when nothing was found).
DetectionRecord undistorted_record(const DetectionRecord &record, const vpCameraParameters &camera);

}  // namespace vservo
