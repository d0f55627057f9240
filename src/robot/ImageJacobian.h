#pragma once
// The image Jacobian (interaction matrix) of a point feature in pixel units.

#include <vector>

#include <visp3/core/vpMatrix.h>

namespace vservo {

/// 2x6 Jacobian of a point's pixel velocity (du/dt, dv/dt) with respect to the camera's
/// velocity screw (v, w) in the camera frame. (u, v) are pixels relative to the principal
/// point, z the point's depth in metres, f the focal length in pixels.
vpMatrix point_image_jacobian(double u, double v, double z, double f);

}  // namespace vservo
