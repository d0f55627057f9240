// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Whole files as strings for tests: write one, read one back (or its lines), list what a folder holds.

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace vservo::test {

/// Writes `bytes` to `path` as they are (its folder created when missing); returns `path`.
inline std::filesystem::path write_file(const std::filesystem::path &path, const std::string &bytes)
{
  if (path.has_parent_path())
    std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return path;
}

/// The bytes of `path`; empty when it cannot be read.
inline std::string read_file(const std::filesystem::path &path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The lines of `path`, without their line ends; none when it cannot be read.
inline std::vector<std::string> read_lines(const std::filesystem::path &path)
{
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

/// The first line of `path`, without its line end; empty when it cannot be read.
inline std::string first_line(const std::filesystem::path &path)
{
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

/// Every file under `dir` (relative path -> contents): what a directory holds, to compare two states.
inline std::map<std::string, std::string> directory_contents(const std::filesystem::path &dir)
{
  std::map<std::string, std::string> contents;
  if (!std::filesystem::is_directory(dir))
    return contents;
  for (const auto &entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      contents[std::filesystem::relative(entry.path(), dir).string()] = read_file(entry.path());
  return contents;
}

/// `count` pseudo-random bytes from `seed` (a fixed generator: the same bytes on every run).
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
