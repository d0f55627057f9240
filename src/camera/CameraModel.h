// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A camera as the simulation uses it: its intrinsics and the size of its images. Whoever
// chooses the camera (a command's option, a test) hands one in; nothing reads a default.

#include <string>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>

namespace vservo {

struct CameraModel {
  /// Intrinsics in pixels, (0, 0) the centre of the top-left pixel.
  vpCameraParameters parameters;
  /// Width x height of the images in pixels; 0 x 0 = not chosen (check_pinhole_camera refuses it).
  cv::Size image_size;
};

/// The course camera: pinhole without distortion, f = 823 px, principal point (512, 384),
/// 1024 x 768 images. The default of the commands' --calibration.
CameraModel course_camera();

/// Inside the image's pixel area: -0.5 <= u <= width - 0.5 and -0.5 <= v <= height - 0.5.
bool inside_image(const cv::Size &image_size, double u, double v);

/// Throws std::invalid_argument, naming `user`, when `camera` has no image size or models a
/// lens distortion (kud or kdu not 0): the renderer and the exact projections are those of
/// a distortion-free pinhole.
void check_pinhole_camera(const CameraModel &camera, const std::string &user);

}  // namespace vservo
