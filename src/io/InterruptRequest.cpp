// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/InterruptRequest.h>

namespace vservo {
namespace {

// A signal handler can reach no object: the flags it sets have to live at namespace scope.
volatile std::sig_atomic_t interrupt_received = 0;
volatile std::sig_atomic_t interrupt_accepted = 0;

void on_interrupt(int) { interrupt_received = 1; }

}  // namespace

bool interrupt_pending() { return interrupt_received != 0 && interrupt_accepted == 0; }

InterruptRequest::InterruptRequest()
{
  interrupt_received = 0;
  interrupt_accepted = 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_);
}

InterruptRequest::~InterruptRequest() { sigaction(SIGINT, &previous_, nullptr); }

bool InterruptRequest::requested() const { return interrupt_received != 0; }

void InterruptRequest::accept_as_end_of_input() { interrupt_accepted = 1; }

}  // namespace vservo
