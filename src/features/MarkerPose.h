#pragma once
// The marker's 6-D pose from a detection (its four reference points and the plate geometry):
// the feature depths of `--depth pose` and the points the closed loop plans on (`--model pose`).

#include <optional>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/features/MarkerDetection.h>
#include <vservo/features/MarkerGeometry.h>
#include <vservo/features/MarkerPlate.h>

namespace vservo {

/// camera_T_marker from the detected p1..p4 and where those points lie on the plate
/// (artwork.reference_points through the plate geometry): OpenCV's IPPE solver for planar
/// targets and its SQPnP solver, their solutions refined by Levenberg-Marquardt, the one with
/// the smallest reprojection error kept; with a distortion model the points are undistorted
/// first (undistorted_pixel). With `near` (where the marker is expected, e.g. the last estimate
/// carried by the camera's motion) the solution refined from it is kept unless it reprojects
/// more than 0.1 px worse, so the estimate does not jump between solutions from frame to frame.
/// nullopt when the detection has no four points or the solver fails.
std::optional<vpHomogeneousMatrix> marker_pose_from_detection(const MarkerDetection &detection,
                                                              const MarkerArtwork &artwork, const Plate &plate,
                                                              const vpCameraParameters &camera,
                                                              const std::optional<vpHomogeneousMatrix> &near = {});

}  // namespace vservo
