// The one line that says why a solve failed, e.g.
//   rally6-problem-1: flight failed in stage burn2 at t = 212.5 s: mass exhausted
// The CLI prefixes it with "ascent: " on stderr; the text report opens with it.
#pragma once

#include <string>

#include "solve/summary.h"

namespace ascent {

// True for the terminations that end a flight physically (as opposed to a target's solve).
bool is_flight_failure(Termination termination);

// Empty for a summary that is ok.
std::string failure_message(const Summary& summary);

// The same without the leading "<mission>: ", for places that name the mission already (a
// sweep's `reason` column): "flight failed in stage burn2 at t = 212.5 s: mass exhausted".
std::string failure_description(const Summary& summary);

}  // namespace ascent
