// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Keeps third-party libraries' own console output from reaching the user unfiltered.
//
// A video that will not open makes OpenCV try its backends in turn, and each (FFmpeg,
// GStreamer, ...) prints its own warnings; a damaged PNG or JPEG makes libpng or libjpeg print
// theirs. They write with their own loggers (av_log, g_printerr, fprintf), which OpenCV's log
// level does not reach and which depend on the backend the machine has. Redirecting file
// descriptor 2 around the call is the one way that silences every one of them; vservo then
// reports what failed in its own single line, naming the file.

#include <cstdio>
#include <string>

namespace vservo {

/// While alive, whatever the process writes to stderr goes to a temporary file instead.
/// Not for long sections: vservo's own messages are held back too.
class SilencedStderr {
public:
  SilencedStderr();
  ~SilencedStderr();
  SilencedStderr(const SilencedStderr &) = delete;
  SilencedStderr &operator=(const SilencedStderr &) = delete;

  /// What the libraries printed so far, for a diagnostic.
  std::string captured() const;

private:
  int saved_ = -1;
  std::FILE *sink_ = nullptr;
};

}  // namespace vservo
