// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Where the binaries find vservo's data (detector configs, motions, sequence specs, plot
// scripts) without a path compiled in: beside the running executable.

#include <filesystem>
#include <string>

namespace vservo::cli {

/// The file `relative` (e.g. "motions/fast.txt", "tools/plot_servo.py") of vservo's share
/// directory, the first that holds it of: $VSERVO_SHARE_DIR when set; share/vservo one level
/// above the executable's folder (installed: <prefix>/bin -> <prefix>/share/vservo); two
/// levels above (build tree: build/src/apps -> build/share/vservo, which links to the source
/// tree's data/ and tools/). Throws std::runtime_error naming every place it looked.
std::filesystem::path share_file(const std::string &relative);

/// The share directory itself, the first of those places that holds vservo's detector configs
/// (`vservo --data-dir` prints it); throws std::runtime_error naming every place it looked.
std::filesystem::path share_directory();

/// The file an option that reads shipped data means by `value`: a bare name (no '/', no '.')
/// that is no file of the current directory, such as "fast" for --motion or "color" for
/// --config, names `<share>/<folder>/<value><extension>`; anything else (and "-", standard
/// input) is a path, used as given. A bare name that vservo does not ship throws std::invalid_argument naming `option`
/// and listing the names it ships.
std::filesystem::path data_file_argument(const std::string &value, const std::string &folder,
                                         const std::string &extension, const std::string &option);

}  // namespace vservo::cli
