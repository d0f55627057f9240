#pragma once
// A fresh directory for one test's files (ScratchDir.h, named after the test), removed
// afterwards, and small file helpers.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "support/ScratchDir.h"

namespace vservo::test {

class ScratchDirectory {
public:
  /// scratch_dir(name): TMPDIR/vservo-<Suite>.<Test>/<name>, empty.
  explicit ScratchDirectory(const std::string &name) : path_(scratch_dir(name)) {}
  ~ScratchDirectory()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory &) = delete;
  ScratchDirectory &operator=(const ScratchDirectory &) = delete;

  const std::filesystem::path &path() const { return path_; }
  std::filesystem::path operator/(const std::string &name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

inline std::filesystem::path write_bytes(const std::filesystem::path &path, const std::string &bytes)
{
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return path;
}

inline std::string read_bytes(const std::filesystem::path &path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Every file under `dir` (relative path -> contents): what a directory holds, to compare two states.
inline std::map<std::string, std::string> directory_contents(const std::filesystem::path &dir)
{
  std::map<std::string, std::string> contents;
  if (!std::filesystem::is_directory(dir))
    return contents;
  for (const auto &entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      contents[std::filesystem::relative(entry.path(), dir).string()] = read_bytes(entry.path());
  return contents;
}

/// `bytes` pseudo-random bytes from `seed` (a fixed generator: the same bytes on every run).
inline std::string random_bytes(std::size_t count, unsigned seed)
{
  std::string bytes(count, '\0');
  unsigned state = seed * 2654435761u + 1u;
  for (char &c : bytes) {
    state = state * 1664525u + 1013904223u;
    c = static_cast<char>(state >> 24);
  }
  return bytes;
}

}  // namespace vservo::test
