// SPDX-License-Identifier: GPL-2.0-or-later
#include "apps/ShareDirectory.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <vservo/core/TextInput.h>
#include <vservo/core/TextList.h>

namespace vservo::cli {
namespace {

std::vector<std::filesystem::path> share_directory_candidates()
{
  std::vector<std::filesystem::path> candidates;
  if (const char *variable = std::getenv("VSERVO_SHARE_DIR"); variable != nullptr && *variable != '\0')
    candidates.emplace_back(variable);
  // Linux only, as the project: /proc/self/exe is the executable's real path, symlinks resolved.
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path folder = executable.parent_path();
    candidates.push_back(folder.parent_path() / "share" / "vservo");
    candidates.push_back(folder.parent_path().parent_path() / "share" / "vservo");
  }
  return candidates;
}

}  // namespace

std::filesystem::path share_file(const std::string &relative)
{
  const std::vector<std::filesystem::path> candidates = share_directory_candidates();
  std::string looked;
  for (const std::filesystem::path &directory : candidates) {
    const std::filesystem::path file = directory / relative;
    if (std::filesystem::exists(file))
      return file;
    looked += (looked.empty() ? "" : ", ") + file.string();
  }
  throw std::runtime_error("vservo's data file " + relative + " not found; looked in: " +
                           (looked.empty() ? std::string("nowhere (/proc/self/exe unreadable)") : looked) +
                           " (install vservo with `cmake --install`, run it from its build tree, or set "
                           "VSERVO_SHARE_DIR to a share/vservo folder)");
}

std::filesystem::path share_directory() { return share_file("config").parent_path(); }

std::filesystem::path data_file_argument(const std::string &value, const std::string &folder,
                                         const std::string &extension, const std::string &option)
{
  const bool bare_name = !value.empty() && value.find_first_of("/.") == std::string::npos && !is_standard_stream(value);
  if (!bare_name || std::filesystem::exists(value))
    return value;
  const std::filesystem::path directory = share_file(folder);
  const std::filesystem::path file = directory / (value + extension);
  if (std::filesystem::is_regular_file(file))
    return file;
  std::vector<std::string> names;
  for (const std::filesystem::directory_entry &entry : std::filesystem::directory_iterator(directory))
    if (entry.path().extension() == extension)
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  throw std::invalid_argument(option + " " + value + ": no such file, and not a name of vservo's shipped " + folder +
                              " (" + join_list(names) + ", in " + directory.string() + ")");
}

}  // namespace vservo::cli

