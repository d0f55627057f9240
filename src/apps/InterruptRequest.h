#pragma once
// Ctrl-C as a request to stop: while an InterruptRequest lives, SIGINT only sets a flag that
// the command's frame loop checks, so the loop ends after the frame in progress and the
// command finishes its files as on a normal end.

#include <csignal>

namespace vservo::cli {

class InterruptRequest {
public:
  /// Installs the SIGINT handler; the destructor restores the previous one.
  InterruptRequest();
  ~InterruptRequest();
  InterruptRequest(const InterruptRequest &) = delete;
  InterruptRequest &operator=(const InterruptRequest &) = delete;

  /// True once SIGINT has arrived.
  bool requested() const;

private:
  struct sigaction previous_ {};
};

}  // namespace vservo::cli
