#include "apps/InterruptRequest.h"

namespace vservo::cli {
namespace {

// A signal handler can reach no object: the flag it sets has to live at namespace scope.
volatile std::sig_atomic_t interrupt_received = 0;

void on_interrupt(int) { interrupt_received = 1; }

}  // namespace

InterruptRequest::InterruptRequest()
{
  interrupt_received = 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_);
}

InterruptRequest::~InterruptRequest() { sigaction(SIGINT, &previous_, nullptr); }

bool InterruptRequest::requested() const { return interrupt_received != 0; }

}  // namespace vservo::cli
