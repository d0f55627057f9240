// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/camera/CameraParameterFile.h>

#include <algorithm>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <visp3/core/vpXmlParserCamera.h>

#include <vservo/camera/CameraXmlCheck.h>
#include <vservo/core/InputPath.h>

namespace vservo {
namespace {

/// Redirects std::cout and std::cerr into one buffer while it lives: ViSP's parser prints
/// "Found camera with name" and its errors there, several lines each.
class CapturedOutput {
public:
  CapturedOutput() : out_(std::cout.rdbuf(captured_.rdbuf())), err_(std::cerr.rdbuf(captured_.rdbuf())) {}
  ~CapturedOutput()
  {
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }
  CapturedOutput(const CapturedOutput &) = delete;
  CapturedOutput &operator=(const CapturedOutput &) = delete;

private:
  std::ostringstream captured_;
  std::streambuf *out_;
  std::streambuf *err_;
};

bool parse_model(vpXmlParserCamera &parser, vpCameraParameters &camera, const std::filesystem::path &path,
                 const std::string &camera_name, vpCameraParameters::vpCameraParametersProjType model)
{
  const CapturedOutput quiet;
  return parser.parse(camera, path.string(), camera_name, model) == vpXmlParserCamera::SEQUENCE_OK;
}

/// The file checked whole (CameraXmlCheck.h), and the camera `camera_name` of it, with a model
/// of one of `types`; else an error listing what the file has.
void require_camera(const std::filesystem::path &path, const std::string &camera_name,
                    const std::vector<std::string> &types)
{
  if (const std::string problem = regular_file_problem(path); !problem.empty())
    throw std::runtime_error("camera parameters " + path.string() + ": " + problem);
  const CameraFileContents contents = check_camera_file(path);
  std::string names;
  for (const CameraFileContents::Camera &camera : contents.cameras) {
    names += (names.empty() ? "'" : ", '") + camera.name + "'";
    if (camera.name != camera_name)
      continue;
    for (const std::string &type : camera.models)
      if (std::find(types.begin(), types.end(), type) != types.end())
        return;
    std::string models;
    for (const std::string &type : camera.models)
      models += (models.empty() ? "" : ", ") + type;
    throw std::runtime_error("camera parameters " + path.string() + ": camera '" + camera_name + "' has no " +
                             types.front() + (types.size() > 1 ? " or " + types.back() : std::string()) +
                             " model (it has: " + models + ")");
  }
  throw std::runtime_error("camera parameters " + path.string() + ": no camera named '" + camera_name +
                           "' (the file has " + names + "); give its <name> with --camera-name");
}

CameraCalibration calibration_of(const vpXmlParserCamera &parser, const vpCameraParameters &camera)
{
  return {camera, parser.getCameraName(), parser.getWidth(), parser.getHeight()};
}

}  // namespace

CameraCalibration load_camera_parameters(const std::filesystem::path &path, const std::string &camera_name)
{
  require_camera(path, camera_name, {"perspectiveProjWithDistortion", "perspectiveProjWithoutDistortion"});
  vpCameraParameters camera;
  vpXmlParserCamera parser;
  // Width and height 0: any image size; check_calibrated_size compares it with the frames.
  if (!parse_model(parser, camera, path, camera_name, vpCameraParameters::perspectiveProjWithDistortion) &&
      !parse_model(parser, camera, path, camera_name, vpCameraParameters::perspectiveProjWithoutDistortion))
    throw std::runtime_error("camera parameters " + path.string() + ": no camera named '" + camera_name +
                             "' with a perspectiveProjWithDistortion or perspectiveProjWithoutDistortion model "
                             "(ViSP's camera XML: <root><camera><name>...</name><model>...); give its <name> with "
                             "--calibration-name");
  return calibration_of(parser, camera);
}

CameraCalibration load_pinhole_camera_parameters(const std::filesystem::path &path, const std::string &camera_name)
{
  require_camera(path, camera_name, {"perspectiveProjWithoutDistortion"});
  vpCameraParameters camera;
  vpXmlParserCamera parser;
  if (!parse_model(parser, camera, path, camera_name, vpCameraParameters::perspectiveProjWithoutDistortion))
    throw std::runtime_error("camera parameters " + path.string() + ": no camera named '" + camera_name +
                             "' with a perspectiveProjWithoutDistortion model (the simulation renders a "
                             "distortion-free camera); give its <name> with --calibration-name");
  return calibration_of(parser, camera);
}

CameraModel load_simulated_camera(const std::filesystem::path &path, const std::string &camera_name)
{
  const CameraCalibration calibration = load_pinhole_camera_parameters(path, camera_name);
  const std::string camera = "camera parameters " + path.string() + ": camera '" + calibration.name + "'";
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

void check_calibrated_size(const CameraCalibration &calibration, const cv::Size &frame_size, const std::string &frame)
{
  const bool width_fits = calibration.width == 0 || static_cast<int>(calibration.width) == frame_size.width;
  const bool height_fits = calibration.height == 0 || static_cast<int>(calibration.height) == frame_size.height;
  if (!width_fits || !height_fits)
    throw std::runtime_error("frame " + frame + " is " + std::to_string(frame_size.width) + " x " +
                             std::to_string(frame_size.height) + " px but camera '" + calibration.name +
                             "' was calibrated for " + std::to_string(calibration.width) + " x " +
                             std::to_string(calibration.height) + " px");
}

}  // namespace vservo
