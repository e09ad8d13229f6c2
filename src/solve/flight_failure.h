// How a flight that stopped early is told: as one failed trial's reason (its iterate in
// summary.json, its line in the live log) and as the failure of a whole solve.
#pragma once

#include <string>

#include "flight/flight_outcome.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// "flight failed in stage coast1 at t = 560 s: ground impact (altitude -1.97 km, speed 1.84 km/s)".
// The stage and time come first, as failure_description() puts them for a failed solve.
std::string trial_failure_text(const MissionSettings& mission, const FlightOutcome& outcome);

// Marks the summary failed by a flight that stopped early. The stage and the time go into their
// own fields (the messages put them first); the reason says what happened and, in `context`,
// which flight it was. A ground impact also gives the summary its `impact` (where it came down).
void fail_flight(Summary& summary, const MissionSettings& mission, const FlightOutcome& outcome,
                 const std::string& context);

}  // namespace ascent
