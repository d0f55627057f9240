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

}  // namespace vservo::cli
