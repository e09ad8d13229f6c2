// A request to stop (SIGINT/SIGTERM), as every layer may poll it: the CLI's handler
// (cli/interrupt.h) only records the signal here; the observers of a solve and the flights
// themselves (flight/fly_with_events.h, every few thousand evaluations of the right-hand side)
// poll it and throw Interrupted, which unwinds (removing any staged output) to exit 130. Polling
// inside a flight is what makes a long flight stop promptly: between flights was 6.6 s late for
// one of 50 s (issue 23, item 8).
#pragma once

#include <exception>

namespace ascent {

class Interrupted : public std::exception {
 public:
  const char* what() const noexcept override { return "interrupted"; }
};

// Async-signal-safe: it only stores the signal's number.
void note_interrupt(int signal_number) noexcept;
bool interrupted() noexcept;
void throw_if_interrupted();
// Forgets a recorded signal: for a test that raises one and then goes on flying.
void clear_interrupt() noexcept;

}  // namespace ascent
