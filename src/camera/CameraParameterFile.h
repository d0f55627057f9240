// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A calibrated camera read from ViSP's camera XML file (vpXmlParserCamera), the format ViSP's
// calibration example writes.

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>

#include <vservo/camera/CameraModel.h>

namespace vservo {

/// One camera of the file: its intrinsics and the image size they were calibrated for.
struct CameraCalibration {
  /// perspectiveProjWithDistortion (px, py, u0, v0, kud, kdu) when the file has that model
  /// for the camera, else perspectiveProjWithoutDistortion.
  vpCameraParameters camera;
  std::string name;
  /// 0 when the file does not say.
  unsigned width = 0;
  unsigned height = 0;
};

/// The name ViSP's calibration example gives the camera it writes (its --camera-name default).
inline const char *const kDefaultCameraName = "Camera";

/// Reads the camera `camera_name` of the XML file `path` (any image size), checked whole first
/// (check_camera_file, CameraXmlCheck.h: one line naming FILE:LINE and the element). Throws
/// std::runtime_error naming the file and the camera when the file is missing, is not a ViSP
/// camera file, or holds no perspective model for a camera of that name.
CameraCalibration load_camera_parameters(const std::filesystem::path &path,
                                         const std::string &camera_name = kDefaultCameraName);

/// The same for a distortion-free camera: the perspectiveProjWithoutDistortion model of
/// `camera_name` (a ViSP calibration file holds it beside the model with distortion). Throws
/// std::runtime_error naming the file and the camera when there is none.
CameraCalibration load_pinhole_camera_parameters(const std::filesystem::path &path,
                                                 const std::string &camera_name = kDefaultCameraName);

/// The largest image side the renderer is asked for (a 8192 x 8192 view is 256 MB of RGBA).
constexpr int kMaxSimulatedSidePx = 8192;

/// The simulated camera of the file: the perspectiveProjWithoutDistortion model of
/// `camera_name` at the file's image size. Throws std::runtime_error naming the file and the
/// camera when load_pinhole_camera_parameters does, when the file gives no image size or one
/// beyond kMaxSimulatedSidePx, and std::invalid_argument when check_pinhole_camera refuses it.
CameraModel load_simulated_camera(const std::filesystem::path &path, const std::string &camera_name = kDefaultCameraName);

/// Throws std::runtime_error when `frame_size` is not the calibration's image size (a
/// calibration without a size fits every frame); `frame` names the frame in the message.
void check_calibrated_size(const CameraCalibration &calibration, const cv::Size &frame_size,
                           const std::string &frame);

}  // namespace vservo
