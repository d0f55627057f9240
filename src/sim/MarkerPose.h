#pragma once
// The marker's 6-D pose from a detection (its four reference points and the plate geometry),
// and the constant-velocity extrapolation of a pose: what `--predict pose` feeds forward.

#include <optional>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "features/MarkerDetection.h"
#include "sim/MarkerTextures.h"
#include "sim/PlateGeometry.h"

namespace vservo {

/// camera_T_marker from the detected p1..p4 and where those points lie on the plate
/// (artwork.reference_points through the plate geometry): OpenCV's IPPE solver for planar
/// targets, which handles the two-fold ambiguity of a plane seen by four points. nullopt when
/// the detection has no four points or the solver fails.
std::optional<vpHomogeneousMatrix> marker_pose_from_detection(const MarkerDetection &detection,
                                                              const MarkerArtwork &artwork, const Plate &plate,
                                                              const vpCameraParameters &camera);

/// The pose one step after `current` if the motion from `previous` to `current` repeats:
/// the position moves on by the same world-frame displacement, the orientation turns on by the
/// same world-frame rotation (R_next = R_c R_p^T R_c). Exact for constant translational
/// velocity and for a constant rotation rate about a fixed axis.
vpHomogeneousMatrix extrapolate_constant_velocity(const vpHomogeneousMatrix &previous,
                                                  const vpHomogeneousMatrix &current);

}  // namespace vservo
