#include "apps/CameraArguments.h"

namespace vservo::cli {

void declare_camera_options(CommandLine &cl, const std::string &params_help)
{
  cl.value("camera-params", "FILE.xml", params_help, std::nullopt, true)
      .value("camera-name", "NAME", "the camera's <name> in --camera-params", kDefaultCameraName);
}

std::optional<CameraCalibration> camera_calibration_from(const CommandLine &cl)
{
  if (!cl.has("camera-params"))
    return std::nullopt;
  return load_camera_parameters(cl.text("camera-params"), cl.text("camera-name"));
}

CameraModel simulated_camera_from(const CommandLine &cl)
{
  if (!cl.has("camera-params"))
    return course_camera();
  return load_simulated_camera(cl.text("camera-params"), cl.text("camera-name"));
}

std::string simulated_camera_help()
{
  return "the simulated camera (ViSP's camera XML, its perspectiveProjWithoutDistortion model; the views are "
         "rendered at its <image_width> x <image_height>); default: the course camera (f = 823 px, principal point "
         "(512, 384), 1024 x 768)";
}

}  // namespace vservo::cli
