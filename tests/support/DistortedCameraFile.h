// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A calibrated camera with a strong distortion, as ViSP's calibration writes its XML file, and
// ViSP's documented model of it written out, for the tests of camera files and undistorted points.

#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/core.hpp>

#include "support/ScratchDirectory.h"

namespace vservo::test {

// A strong barrel distortion, so that the undistorted points move by pixels at the marker;
// kdu is close to kud's inverse over the marker's part of the image.
inline constexpr double kKud = -0.35, kKdu = 0.37;

/// A camera file in `dir` as ViSP's calibration writes it: both models of one camera.
inline std::filesystem::path camera_file(const ScratchDirectory &dir, const std::string &name, unsigned width = 1024,
                                         unsigned height = 768)
{
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<root>\n  <camera>\n    <name>Camera</name>\n"
                      << "    <image_width>" << width << "</image_width>\n    <image_height>" << height
                      << "</image_height>\n"
                      << "    <model>\n      <type>perspectiveProjWithoutDistortion</type>\n      <px>800</px>\n"
                      << "      <py>805</py>\n      <u0>515</u0>\n      <v0>380</v0>\n    </model>\n"
                      << "    <model>\n      <type>perspectiveProjWithDistortion</type>\n      <px>823</px>\n"
                      << "      <py>823</py>\n      <u0>512</u0>\n      <v0>384</v0>\n      <kud>" << kKud
                      << "</kud>\n      <kdu>" << kKdu << "</kdu>\n    </model>\n  </camera>\n</root>\n";
  return path;
}

/// ViSP's documented model (vpCameraParameters): x = (u - u0)(1 + kdu r^2) / px, back to the
/// pixels of the camera without distortion, written out independently of ViSP's code.
inline cv::Point2d expected_undistorted(const cv::Point2d &p)
{
  const double dx = (p.x - 512) / 823, dy = (p.y - 384) / 823;
  const double factor = 1 + kKdu * (dx * dx + dy * dy);
  return {512 + (p.x - 512) * factor, 384 + (p.y - 384) * factor};
}

}  // namespace vservo::test
