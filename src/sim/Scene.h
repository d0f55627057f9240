// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The fixed facts of the simulated scene: marker start pose, background pose, tracked points
// (the camera is handed in: CameraModel.h).

#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPoint.h>

namespace vservo {

/// The marker frame's start pose in world: (-0.0315, -0.819, 1.649), RPY(0, 0, -90 deg).
vpHomogeneousMatrix marker_start_pose();

/// The background plane's pose in world: (-0.15, -2.1, 1.5), RPY(0, 180 deg, -90 deg).
vpHomogeneousMatrix background_pose();

/// Points tracked by the image-Jacobian experiment, in the marker frame (metres):
/// 1 = the origin; 2 = the first two of 3; 3 = (0.15, 0.15, 0), (-0.15, 0.15, 0), (0.15, -0.15, 0).
std::vector<vpPoint> tracked_marker_points(int count);

}  // namespace vservo
