#pragma once
// The pinhole camera's geometry, in one place: its matrix K, a camera-frame point's pixel and
// back, and the conversion between pixels and normalised image coordinates (x, y) = (X / Z, Y / Z).

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>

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

}  // namespace vservo
