// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Ctrl-C as a request to stop: while an InterruptRequest lives, SIGINT only sets a flag that
// the command's frame loop checks, so the loop ends after the frame in progress. The flag
// also stops every commit of io/OutputFiles.h: an interrupted run leaves the previous output as
// it was, unless the command declares the interrupt the normal end of its input (a live camera
// has no other end). Without an InterruptRequest, SIGINT ends the process before any commit.

#include <csignal>
#include <stdexcept>
#include <string>

namespace vservo {

/// Thrown by a commit after an interrupt: the command's output was left as it was.
class Interrupted : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// True when SIGINT arrived while an InterruptRequest lived and was not accepted as the end
/// of the input.
bool interrupt_pending();

class InterruptRequest {
public:
  /// Installs the SIGINT handler; the destructor restores the previous one.
  InterruptRequest();
  ~InterruptRequest();
  InterruptRequest(const InterruptRequest &) = delete;
  InterruptRequest &operator=(const InterruptRequest &) = delete;

  /// True once SIGINT has arrived.
  bool requested() const;
  /// Declares the interrupt the normal end of the input: commits go ahead.
  void accept_as_end_of_input();

private:
  struct sigaction previous_ {};
};

}  // namespace vservo
