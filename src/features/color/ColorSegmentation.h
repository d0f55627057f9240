// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Colour classes of the colour marker and the coarse search for its discs.

#include <vector>

#include <opencv2/core.hpp>

#include <vservo/features/color/ColorMarkerParams.h>
#include <vservo/features/color/DiscBlob.h>

namespace vservo {

enum class ColorClass : unsigned char { other, plate, red, blue };

/// Classifies a BGR pixel by channel ratios. Ratios, not absolute levels, because the hard
/// sequence's light changes brightness by a factor of two but barely changes chromaticity.
class ColorClassifier {
public:
  explicit ColorClassifier(const ColorMarkerParams &params);

  ColorClass operator()(const cv::Vec3b &bgr) const
  {
    const int b = bgr[0], g = bgr[1], r = bgr[2];
    // Fixed point (ratio * 256) keeps this to integer multiplies: it runs on every sample.
    if (r >= min_level_ && r * 256 > red_g_ * g && r * 256 > red_b_ * b)
      return ColorClass::red;
    if (b >= min_level_ && b * 256 > blue_g_ * g && b * 256 > blue_r_ * r)
      return ColorClass::blue;
    if (g >= min_level_ && g * 256 > plate_r_ * r && g * 256 > plate_b_ * b)
      return ColorClass::plate;
    return ColorClass::other;
  }

private:
  int min_level_, red_g_, red_b_, blue_g_, blue_r_, plate_r_, plate_b_;
};

/// The red and blue blobs of `image` (CV_8UC3, BGR) that look like discs on the plate:
/// plausible area, elliptic shape, surrounded by plate colour. Found on a grid of every
/// `scan_step`-th pixel whose phase is fixed to the parent image when `image` is a region of
/// a larger one, so that a region and the whole frame see the same samples (tracking mode
/// then gives the same result as a full search).
std::vector<DiscBlob> find_disc_blobs(const cv::Mat &image, const ColorMarkerParams &params);

/// Fraction of the points that lie inside the image on a pixel of plate colour.
double plate_fraction(const cv::Mat &image, const std::vector<cv::Point2d> &points, const ColorClassifier &classify);

}  // namespace vservo
