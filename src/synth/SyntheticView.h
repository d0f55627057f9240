// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Where the marker is in a synthetic frame, in the terms the sensitivity study varies: the
// image position of its centre, its distance, in-plane rotation and out-of-plane tilts; and
// the exact ground truth of that view in the format of the real sequences.

#include <string>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/core/Homography.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/MarkerTextures.h>

namespace vservo {

/// The marker plate relative to the camera. The nominal view (the defaults): 0.5 m ahead,
/// fronto-parallel, centred, upright (artwork x along image x, artwork y down the image).
struct MarkerView {
  cv::Point2d centre_px{512.0, 384.0};  ///< where the plate's centre projects
  double distance_m = 0.5;             ///< depth of the plate's centre along the optical axis
  double roll_deg = 0.0;               ///< in-plane rotation, clockwise as seen in the image
  double tilt_x_deg = 0.0;             ///< out-of-plane rotation about the camera's x axis
  double tilt_y_deg = 0.0;             ///< out-of-plane rotation about the camera's y axis
};

/// The plate's pose in the camera frame: centre on the ray through centre_px at depth
/// distance_m, orientation Rz(roll) Rx(tilt_x) Ry(tilt_y) applied to the upright view
/// (tilts about axes through the plate's centre parallel to the camera's axes).
vpHomogeneousMatrix camera_T_marker(const MarkerView &view, const vpCameraParameters &camera);

/// The camera of the synthetic frames in world: the PA10's start camera moved 1 m back
/// along its optical axis, so that the background plane is 2.8 m away, behind every marker
/// distance studied (up to 2.5 m), and still fills the view.
vpHomogeneousMatrix synthetic_world_T_camera();

/// Reference points count as visible when inside the image by at least this margin (px).
constexpr double kVisibleMarginPx = 2.0;

/// The ground-truth row of a view: H = the exact artwork -> image homography, c and p1..p4 =
/// H applied to the artwork's reference points, visible = every point in the image by
/// kVisibleMarginPx and in front of the camera, trusted = visible (the geometry is exact),
/// ecc empty (no alignment was made).
GroundTruthFrame exact_ground_truth(const std::string &frame, const MarkerArtwork &artwork, const CameraModel &camera,
                                    const vpHomogeneousMatrix &camera_T_plate);

}  // namespace vservo
