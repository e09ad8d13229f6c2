// SIGINT/SIGTERM for the commands that fly: the handler only records the signal
// (base/interrupt.h), which the solve's observers and the flights poll. The handler resets
// itself, so a second Ctrl-C kills at once.
#pragma once

#include "base/interrupt.h"

namespace ascent {

void install_interrupt_handlers();

}  // namespace ascent
