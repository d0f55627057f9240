// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/SilencedStderr.h>

#include <iostream>

#include <unistd.h>

namespace vservo {

SilencedStderr::SilencedStderr()
{
  std::cerr.flush();
  std::fflush(stderr);
  sink_ = std::tmpfile();
  saved_ = ::dup(STDERR_FILENO);
  if (sink_ && saved_ >= 0)
    ::dup2(::fileno(sink_), STDERR_FILENO);
}

SilencedStderr::~SilencedStderr()
{
  std::fflush(stderr);
  if (saved_ >= 0) {
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  if (sink_)
    std::fclose(sink_);
}

std::string SilencedStderr::captured() const
{
  if (!sink_)
    return "";
  std::fflush(stderr);
  std::string text;
  std::rewind(sink_);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, sink_)) > 0;)
    text.append(buffer, n);
  std::fseek(sink_, 0, SEEK_END);
  return text;
}

}  // namespace vservo
