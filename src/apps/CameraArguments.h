#pragma once
// --camera-params FILE.xml and --camera-name NAME, the camera options `vservo detect`,
// `servo`, `track` and `sweep` share (ViSP's camera XML, io/CameraParameterFile.h).

#include <optional>
#include <string>

#include <vservo/camera/CameraParameterFile.h>
#include <vservo/io/CommandLine.h>
#include <vservo/camera/CameraModel.h>

namespace vservo::cli {

/// Declares both options; `params_help` says what the file does for this command.
void declare_camera_options(CommandLine &cl, const std::string &params_help);

/// The file's camera (its model with distortion when it has one) when --camera-params was given.
std::optional<CameraCalibration> camera_calibration_from(const CommandLine &cl);

/// The simulated camera: the file's distortion-free model at the file's image size, or
/// course_camera() without --camera-params. Throws naming the file when it gives no image size
/// or one beyond kMaxSimulatedSidePx.
CameraModel simulated_camera_from(const CommandLine &cl);

/// The largest image side the renderer is asked for (a 8192 x 8192 view is 256 MB of RGBA).
constexpr int kMaxSimulatedSidePx = 8192;

/// The help of --camera-params for a simulating command.
std::string simulated_camera_help();

}  // namespace vservo::cli
