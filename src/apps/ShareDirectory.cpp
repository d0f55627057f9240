#include "apps/ShareDirectory.h"

#include <cstdlib>
#include <stdexcept>
#include <vector>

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

}  // namespace vservo::cli
