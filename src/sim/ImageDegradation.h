// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Image degradations for testing the loop under hard conditions. A plain parameter struct:
// the defaults leave the image untouched.

#include <cstdint>

#include <opencv2/core.hpp>

namespace vservo {

struct ImageDegradation {
  double illumination_gain = 1.0;  ///< multiplies every channel (saturating at 255)
  double blur_sigma_px = 0.0;      ///< Gaussian blur sigma in pixels; 0 = none
  double noise_sigma = 0.0;        ///< additive Gaussian sensor noise, grey levels; 0 = none
  std::uint64_t noise_seed = 1;    ///< noise of frame k uses seed + k: runs are repeatable

  bool is_identity() const { return illumination_gain == 1.0 && blur_sigma_px <= 0.0 && noise_sigma <= 0.0; }
};

/// Applies gain, then blur, then noise to an 8-bit image in place. `frame_index` picks the
/// frame's noise. Throws std::invalid_argument for negative or non-finite parameters.
void degrade_image(cv::Mat &image, const ImageDegradation &degradation, std::uint64_t frame_index);

}  // namespace vservo
