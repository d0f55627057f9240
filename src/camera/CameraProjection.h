// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The pinhole camera's geometry, in one place: its matrix K, a camera-frame point's pixel and
// back, and the conversion between pixels and normalised image coordinates (x, y) = (X / Z, Y / Z).

#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/camera/CameraModel.h>

namespace vservo {

/// K = [px 0 u0; 0 py v0; 0 0 1] (vpCameraParameters::get_K()) as OpenCV's functions take it.
cv::Matx33d camera_matrix(const vpCameraParameters &camera);

/// The pixel of normalised coordinates (x, y) through the camera's model, its distortion
/// included (vpMeterPixelConversion::convertPoint).
cv::Point2d pixel_of(const vpCameraParameters &camera, double x, double y);

/// The normalised coordinates (x, y) of `pixel` through the camera's model, its distortion
/// removed (vpPixelMeterConversion::convertPoint).
cv::Point2d normalised_of(const vpCameraParameters &camera, const cv::Point2d &pixel);

/// The pinhole projection u = u0 + px X / Z, v = v0 + py Y / Z of a camera-frame point (X, Y, Z)
/// (3 or more entries; distortion is not modelled). False, with u and v untouched, unless
/// Z > 1e-9 m: a point at or behind the optical centre has no pixel.
bool project_to_pixel(const vpCameraParameters &camera, const vpColVector &point_in_camera, double &u, double &v);

/// The camera-frame point at depth `z` (metres) that projects to `pixel`:
/// ((u - u0) z / px, (v - v0) z / py, z), the inverse of project_to_pixel.
vpColVector point_at_depth(const vpCameraParameters &camera, const cv::Point2d &pixel, double z);

/// The exact pixels of points given in an object's frame (metres) seen by a camera: the truth
/// the servo loop's errors are measured against.
struct ExactProjection {
  std::vector<cv::Point2d> normalised;  ///< (x, y) = (X / Z, Y / Z); (0, 0) behind the camera
  std::vector<cv::Point2d> pixels;      ///< (x, y) through the camera's model; (0, 0) behind it
  std::vector<double> depths;           ///< Z of each point in the camera frame
  bool in_front = true;             ///< every point has Z > 1e-9 m (its pixel is defined)
  bool in_image = true;             ///< every point is in front and inside the image (inside_image)
};

/// `points` (x, y, z each, the object's frame) seen by `camera` with the object at `camera_T_object`.
ExactProjection project_object_points(const CameraModel &camera, const vpHomogeneousMatrix &camera_T_object,
                                      const std::vector<vpColVector> &points);

/// max_i |a_i - b_i| (pixels) of two lists of the same length; 0 for empty lists.
double max_pixel_distance(const std::vector<cv::Point2d> &a, const std::vector<cv::Point2d> &b);

}  // namespace vservo
