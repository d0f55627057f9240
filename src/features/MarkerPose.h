// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The marker's 6-D pose from a detection (its four reference points and the plate geometry):
// the feature depths of `--depth pose` and the points the closed loop plans on (`--model pose`).

#include <optional>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPoint.h>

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

/// The marker pose frame after frame, as a loop that moves the camera sees it: each estimate is
/// made near where the last one puts the marker now (the last world pose seen from the camera's
/// new pose), so the pose does not flip between the two solutions of a plate seen nearly face-on.
class MarkerPoseFollower {
public:
  /// All three must outlive the follower.
  MarkerPoseFollower(const MarkerArtwork &artwork, const Plate &plate, const vpCameraParameters &camera);

  /// camera_T_marker from `detection` seen from `world_T_camera` (marker_pose_from_detection);
  /// nullopt when the solver fails, and then the next estimate starts afresh.
  std::optional<vpHomogeneousMatrix> update(const MarkerDetection &detection, const vpHomogeneousMatrix &world_T_camera);

  /// Drops the last estimate (the marker was lost).
  void forget() { last_world_T_marker_.reset(); }

private:
  const MarkerArtwork &artwork_;
  const Plate &plate_;
  const vpCameraParameters &camera_;
  std::optional<vpHomogeneousMatrix> last_world_T_marker_;
};

/// The depth Z of each of `points_in_marker` (x, y, z in metres, the marker frame) with the marker
/// at `camera_T_marker`; `fallback` for a point at or behind the camera.
std::vector<double> point_depths(const vpHomogeneousMatrix &camera_T_marker, const std::vector<vpColVector> &points_in_marker,
                                 double fallback);

/// `points_in_marker` placed in the world by `world_T_marker`, as vpPoints (oX, oY, oZ).
std::vector<vpPoint> points_in_world(const vpHomogeneousMatrix &world_T_marker,
                                     const std::vector<vpColVector> &points_in_marker);

}  // namespace vservo
