// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/TextInput.h>

#include <vservo/core/InputPath.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <system_error>

namespace vservo {

namespace {

std::string read_standard_input(const std::string &what)
{
  const std::string name = what + " - (standard input)";
  std::string text;
  char buffer[65536];
  while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(std::cin.gcount()));
    if (text.size() > kMaxTextInputBytes)
      throw std::runtime_error(name + ": more than the " + std::to_string(kMaxTextInputBytes >> 20) +
                               " MiB a text input may have");
  }
  if (std::cin.bad())
    throw std::runtime_error(name + ": read error: " + std::strerror(errno));
  strip_utf8_bom(text);
  return text;
}

}  // namespace

bool is_standard_stream(const std::filesystem::path &path) { return path == kStandardStream; }

std::string read_text_input(const std::filesystem::path &path, const std::string &what)
{
  if (is_standard_stream(path))
    return read_standard_input(what);
  const std::string name = what + " " + path.string();
  std::error_code error;
  const std::string problem = regular_file_problem(path);
  if (problem == "a directory")
    throw std::runtime_error(name + ": is a directory, expected a file");
  if (!problem.empty())
    throw std::runtime_error(name + ": " + problem);
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxTextInputBytes)
    throw std::runtime_error(name + ": " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(kMaxTextInputBytes >> 20) + " MiB a text input may have");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(name + ": cannot open: " + std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    throw std::runtime_error(name + ": read error: " + std::strerror(errno));
  strip_utf8_bom(text);
  return text;
}

void strip_utf8_bom(std::string &text)
{
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    text.erase(0, 3);
}

std::string quoted_excerpt(const std::string &text, std::size_t max_chars)
{
  std::string out = "'";
  std::size_t shown = 0;
  for (const char c : text) {
    if (shown == max_chars) {
      out += "...";
      break;
    }
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      out += escaped;
    }
    ++shown;
  }
  return out + "'";
}

}  // namespace vservo
