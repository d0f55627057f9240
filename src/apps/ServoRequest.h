// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// `vservo servo`'s command line read into what one run needs. The command and the Python
// package's vservo.servo both read their options here, so that the same options make the
// same loop.

#include <filesystem>
#include <optional>
#include <string>

#include <vservo/features/MarkerKind.h>
#include <vservo/io/CommandLine.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/sim/ImageDegradation.h>

namespace vservo::cli {

/// Whether --out must be given: the command always writes, vservo.servo only when asked.
enum class OutOption { required, optional };

/// The command line of `vservo servo`, every option declared.
CommandLine servo_command_line(OutOption out = OutOption::required);

/// --dt and --tau as given: a number, or measured ("auto"; tau also "frame").
struct ServoTiming {
  std::string dt_text, tau_text;
  std::optional<double> dt;
  std::optional<double> tau;
};

/// The parsed and checked options of one run. The optional files are empty when not given.
struct ServoRequest {
  MarkerKind kind{};
  /// Every loop option but dt, tau and the desired features, which ServoScene sets.
  ClosedLoopOptions options;
  bool dry_run = false;  ///< --robot none
  ServoTiming timing;
  ImageDegradation degradation;
  std::optional<std::string> camera;  ///< --camera: a camera's or a video's frames instead of the rendered scene
  std::string motion;                 ///< --motion as given (a path or a shipped motion's name)
  std::optional<std::string> desired;  ///< --desired
  std::string texture, background, config, video;
  bool display = false;
  std::filesystem::path out;  ///< empty when --out was not given
};

/// Reads the parsed command line; throws UsageError, naming the option, when the options do
/// not fit together.
ServoRequest servo_request_from(const CommandLine &cl);

}  // namespace vservo::cli
