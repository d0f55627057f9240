// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The imaging conditions of a synthetic frame beyond ImageDegradation (gain, Gaussian blur,
// noise): a linear illumination gradient across the marker, motion blur, the camera's
// gamma, JPEG compression and an occluding object. A plain parameter struct whose defaults
// leave the image untouched, and one function that applies it.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include <vservo/sim/ImageDegradation.h>

namespace vservo {

/// An opaque flat-coloured polygon in front of the marker (image pixels).
struct Occluder {
  std::vector<cv::Point2d> polygon;
  cv::Scalar bgr{90, 90, 90};
};

struct SyntheticConditions {
  /// Gain, Gaussian blur and sensor noise (see ImageDegradation).
  ImageDegradation sensor;
  /// Illumination = gain * (1 + gradient * s), s the signed distance from `gradient_origin`
  /// along `gradient_angle_rad`, divided by `gradient_half_length_px`: with the marker's
  /// centre and half-size there, gradient g lights one edge of the marker 1 + g and the
  /// opposite edge 1 - g times as much (clamped at 0).
  double gradient = 0.0;
  double gradient_angle_rad = 0.0;
  cv::Point2d gradient_origin{512, 384};
  double gradient_half_length_px = 200.0;
  /// Length of the (linear, centred) motion-blur path in pixels; 0 = none.
  double motion_blur_px = 0.0;
  double motion_blur_angle_rad = 0.0;
  /// Camera response: out = 255 * (in / 255)^gamma, applied after the sensor noise.
  double gamma = 1.0;
  /// JPEG quality 1..100 of an encode/decode round trip; 0 = no compression.
  int jpeg_quality = 0;
  std::vector<Occluder> occluders;
};

/// The normalised kernel of a straight motion-blur path of `length_px` at `angle_rad`,
/// centred on the kernel's middle so the blurred image is not shifted (the ground truth is
/// the path's midpoint). Sub-pixel lengths are spread bilinearly. Length 0 gives [1].
cv::Mat motion_blur_kernel(double length_px, double angle_rad);

/// Applies, in the order light reaches the sensor: occluders, illumination (gain and
/// gradient), motion blur, Gaussian blur and noise (degrade_image), gamma, JPEG. `image` is
/// 8-bit BGR. Throws std::invalid_argument for out-of-range parameters.
void apply_synthetic_conditions(cv::Mat &image, const SyntheticConditions &conditions, std::uint64_t frame_index);

}  // namespace vservo
