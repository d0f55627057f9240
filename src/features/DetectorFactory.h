#pragma once
// Builds a detector by its command-line name.

#include <memory>
#include <string>
#include <vector>

#include "features/MarkerDetector.h"

namespace vservo {

/// The names `make_detector` accepts, for help texts and error messages.
std::vector<std::string> detector_names();

/// `config_path` is the detector's YAML parameter file; empty means the compiled-in defaults.
/// Throws std::invalid_argument for an unknown name (the message lists the valid ones).
std::unique_ptr<MarkerDetector> make_detector(const std::string &name, const std::string &config_path = "");

}  // namespace vservo
