#include "cli/interrupt.h"

#include <signal.h>

#include <initializer_list>

// C linkage, as POSIX expects of a signal handler; static keeps it out of other units' way.
extern "C" {
static void on_interrupt(int signal_number) { ascent::note_interrupt(signal_number); }
}

namespace ascent {

void install_interrupt_handlers() {
  for (int signal_number : {SIGINT, SIGTERM}) {
    struct sigaction previous = {};
    sigaction(signal_number, nullptr, &previous);
    // A signal ignored at start stays ignored: that is how a shell keeps ^C off background jobs.
    if (previous.sa_handler == SIG_IGN) continue;
    struct sigaction action = {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(signal_number, &action, nullptr);
  }
}

}  // namespace ascent
