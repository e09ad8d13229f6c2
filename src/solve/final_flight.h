// The final flight of a solve: from launch over every stage, with every target's converged value
// in place. With details (a solve's outputs) it records the trajectory rows, the velocity budget,
// the flight's peaks and the angle-of-attack warnings; without (a sweep's row) only each stage's
// end, the same doubles, taken from the last trial when that trial was this very flight
// (solve/trial_flights.h).
#pragma once

#include <vector>

#include "settings/mission_settings.h"
#include "solve/solve_mission.h"
#include "solve/summary.h"
#include "solve/trial_flights.h"

namespace ascent {

// Fills the summary's stage ends, final state and injections (and with details its budget, events
// and warnings), or marks it failed by the flight.
void fly_final_flight(const MissionSettings& mission, const std::vector<StageSettings>& stages, TrialFlights& flights,
                      const SolveObservers& observers, Summary& summary);

// A solve whose target failed by a ground impact in a trial: the stage ends that trial's flight
// completed, flown again from launch with `stages` as it wrote them (a flight is a pure function
// of its plan and start), into the summary's `stages` (the contract's ground impact).
void add_stage_ends_before_impact(const MissionSettings& mission, const std::vector<StageSettings>& stages,
                                  Summary& summary);

}  // namespace ascent
