// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// --calibration FILE.xml and --calibration-name NAME (older names --camera-params and
// --camera-name), the camera options `vservo detect`, `servo`, `track` and `sweep` share
// (ViSP's camera XML, camera/CameraParameterFile.h).

#include <optional>
#include <string>

#include <vservo/camera/CameraParameterFile.h>
#include <vservo/io/CommandLine.h>
#include <vservo/camera/CameraModel.h>

namespace vservo::cli {

/// Declares both options; `params_help` says what the file does for this command.
void declare_camera_options(CommandLine &cl, const std::string &params_help);

/// The file's camera (its model with distortion when it has one) when --calibration was given.
std::optional<CameraCalibration> camera_calibration_from(const CommandLine &cl);

/// The simulated camera: load_simulated_camera of --calibration, or course_camera() without it.
CameraModel simulated_camera_from(const CommandLine &cl);

/// The help of --calibration for a simulating command.
std::string simulated_camera_help();

}  // namespace vservo::cli
