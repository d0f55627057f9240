// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Reading a text input file (motion file, CSV, YAML) the same way everywhere: a directory, a
// missing file or an absurdly large one is refused with a message naming it, and a UTF-8
// byte-order mark (which editors on Windows write) is dropped.

#include <cstddef>
#include <filesystem>
#include <string>

namespace vservo {

/// Text inputs are read whole; beyond this size a file is not one of ours.
constexpr std::uintmax_t kMaxTextInputBytes = 256u << 20;

/// The name that means standard input (where a file is read) or standard output (where one is
/// written) on the command line.
inline constexpr const char *kStandardStream = "-";

/// True when `path` is kStandardStream.
bool is_standard_stream(const std::filesystem::path &path);

/// The contents of `path` without a leading UTF-8 BOM; "-" (kStandardStream) reads standard
/// input to its end. `what` names the file's role in the messages ("motion file"). Throws
/// std::runtime_error "WHAT PATH: is a directory, ..." etc.
std::string read_text_input(const std::filesystem::path &path, const std::string &what);

/// Removes a leading UTF-8 byte-order mark (EF BB BF) from `text`.
void strip_utf8_bom(std::string &text);

/// `text` in quotes for a message: bytes outside printable ASCII as \xNN, at most `max_chars`
/// characters (then "..."), so that a binary file's contents never reach the terminal raw.
std::string quoted_excerpt(const std::string &text, std::size_t max_chars = 40);

}  // namespace vservo
