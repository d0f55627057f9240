// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Shared by the fuzz targets: the libFuzzer entry point and a check that aborts, so a
// violated invariant is a crash both under libFuzzer and under the replay driver.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

/// For loaders that read files: the input written to one per-process scratch file
/// TMPDIR/vservo-fuzz-<name>-<pid><extension>, returned.
inline std::filesystem::path fuzz_input_file(const std::uint8_t *data, std::size_t size, const std::string &name,
                                             const std::string &extension)
{
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("vservo-fuzz-" + name + "-" + std::to_string(::getpid()) + extension);
  std::ofstream out(scratch, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
  return scratch;
}

#define VSERVO_FUZZ_CHECK(condition)                                                        \
  do {                                                                                      \
    if (!(condition)) {                                                                     \
      std::fprintf(stderr, "fuzz invariant violated: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                         \
    }                                                                                       \
  } while (false)
