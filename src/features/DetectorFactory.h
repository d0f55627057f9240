// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Builds a detector by its command-line name.

#include <memory>
#include <string>

#include <vservo/features/MarkerDetector.h>
#include <vservo/core/ParameterFile.h>

namespace vservo {

/// `name` is one of marker_kind_names() (MarkerKind.h): every marker has its detector.
/// `config_path` is the detector's YAML parameter file; empty means the compiled-in defaults.
/// `overrides` replace parameters by name after the file (command-line settings such as
/// {"reference", IMG} for texture); a detector without such a parameter throws.
/// Throws std::invalid_argument for an unknown name (the message lists the valid ones).
std::unique_ptr<MarkerDetector> make_detector(const std::string &name, const std::string &config_path = "",
                                              const ParameterOverrides &overrides = {});

}  // namespace vservo
