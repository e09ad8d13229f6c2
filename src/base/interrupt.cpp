#include "base/interrupt.h"

#include <csignal>

namespace ascent {
namespace {

volatile std::sig_atomic_t interrupt_signal = 0;

}  // namespace

void note_interrupt(int signal_number) noexcept { interrupt_signal = signal_number; }

void clear_interrupt() noexcept { interrupt_signal = 0; }

bool interrupted() noexcept { return interrupt_signal != 0; }

void throw_if_interrupted() {
  if (interrupted()) throw Interrupted();
}

}  // namespace ascent
