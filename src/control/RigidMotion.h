// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The rigid motion between two sets of the same points (least squares, Umeyama, no scale), for
// the predictors that extrapolate a point set's motion as a whole.

#include <optional>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPoint.h>

namespace vservo {

/// M with to_i ~ M from_i (world-frame coordinates oX, oY, oZ of the points), or nothing when the
/// points do not fix a rotation (fewer than three, or collinear).
std::optional<vpHomogeneousMatrix> rigid_motion(const std::vector<vpPoint> &from, const std::vector<vpPoint> &to);

/// `points` moved by M.
std::vector<vpPoint> moved_by(const vpHomogeneousMatrix &motion, const std::vector<vpPoint> &points);

}  // namespace vservo
