// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// What an input path is, before anything opens it: opening a FIFO blocks until a writer comes,
// a device can be read forever, and a loop of symbolic links reads as "no such file". Every
// reader of input files asks here first, so that each is refused at once with what it is.

#include <filesystem>
#include <string>

namespace vservo {

/// "" for a regular file (symbolic links followed); else what `path` is, for a message:
/// "no such file", "a loop of symbolic links", "a directory", "a FIFO (named pipe)",
/// "a character device", "a block device", "a socket", "not readable: ..." (a stat error).
std::string regular_file_problem(const std::filesystem::path &path);

/// True for a character device: what a camera (/dev/videoN) is.
bool is_character_device(const std::filesystem::path &path);

}  // namespace vservo
