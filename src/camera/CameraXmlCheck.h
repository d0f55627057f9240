// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The strict reading of ViSP's camera XML that vpXmlParserCamera does not do: ViSP reads each
// number with strtod (so "800,5" is 800, "0x10" is 16, "nan" is NaN), takes the first of two
// elements of a name, ignores unknown ones and says "no camera" for a file that is not XML or
// is cut off. Every camera file is checked here first, with the rules of the command line.

#include <filesystem>
#include <string>
#include <vector>

namespace vservo {

/// What the check found: the cameras of the file by name, with their model types.
struct CameraFileContents {
  struct Camera {
    std::string name;
    std::vector<std::string> models;  ///< "perspectiveProjWithDistortion", ...
  };
  std::vector<Camera> cameras;
};

/// Checks the whole file against ViSP 3.5's camera XML (<root><camera><name> <image_width>
/// <image_height> <subsampling_*> <full_*> <model><type> <px> <py> <u0> <v0> [<kud> <kdu>]
/// </model>... <additional_information>...</camera>...</root>). Throws std::runtime_error with
/// one line "camera parameters FILE:LINE: ..." naming the element at fault: a file that is not
/// XML or is cut off (libxml2's reason), an unknown, duplicate or missing element, a value that
/// is no plain decimal (parse_decimal, core/DecimalNumber.h) or whole number, a value out of its
/// range (valid::focal_length_px, camera_image_side_px, radial_distortion; the principal point
/// within the image),
/// two cameras of one name.
CameraFileContents check_camera_file(const std::filesystem::path &path);

}  // namespace vservo
