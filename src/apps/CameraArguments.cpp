// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/CameraArguments.h"

namespace vservo::cli {

void declare_camera_options(CommandLine &cl, const std::string &params_help)
{
  // --camera is a camera device (detect), so the intrinsics file is the calibration.
  cl.value("calibration", "FILE.xml", params_help, std::nullopt, true)
      .alias("camera-params")
      .value("calibration-name", "NAME", "the camera's <name> in --calibration", kDefaultCameraName)
      .alias("camera-name");
}

std::optional<CameraCalibration> camera_calibration_from(const CommandLine &cl)
{
  if (!cl.has("calibration"))
    return std::nullopt;
  return load_camera_parameters(cl.text("calibration"), cl.text("calibration-name"));
}

CameraModel simulated_camera_from(const CommandLine &cl)
{
  if (!cl.has("calibration"))
    return course_camera();
  return load_simulated_camera(cl.text("calibration"), cl.text("calibration-name"));
}

std::string simulated_camera_help()
{
  return "the simulated camera (ViSP's camera XML, its perspectiveProjWithoutDistortion model; the views are "
         "rendered at its <image_width> x <image_height>); without it, the default camera (1024 x 768, f = 823 px, "
         "principal point (512, 384))";
}

}  // namespace vservo::cli
