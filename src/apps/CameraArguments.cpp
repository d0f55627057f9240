#include "apps/CameraArguments.h"

#include <stdexcept>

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
  const std::string path = cl.text("camera-params");
  const CameraCalibration calibration = load_pinhole_camera_parameters(path, cl.text("camera-name"));
  const std::string camera = "camera parameters " + path + ": camera '" + calibration.name + "'";
  if (calibration.width == 0 || calibration.height == 0)
    throw std::runtime_error(camera + " gives no image size; the views are rendered at the camera's size: add "
                             "<image_width> and <image_height>");
  if (calibration.width > kMaxSimulatedSidePx || calibration.height > kMaxSimulatedSidePx)
    throw std::runtime_error(camera + " takes " + std::to_string(calibration.width) + " x " +
                             std::to_string(calibration.height) + " px images; the renderer draws at most " +
                             std::to_string(kMaxSimulatedSidePx) + " px a side");
  const CameraModel model{calibration.camera,
                          cv::Size(static_cast<int>(calibration.width), static_cast<int>(calibration.height))};
  check_pinhole_camera(model, camera);
  return model;
}

std::string simulated_camera_help()
{
  return "the simulated camera (ViSP's camera XML, its perspectiveProjWithoutDistortion model; the views are "
         "rendered at its <image_width> x <image_height>); default: the course camera (f = 823 px, principal point "
         "(512, 384), 1024 x 768)";
}

}  // namespace vservo::cli
