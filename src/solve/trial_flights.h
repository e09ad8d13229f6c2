// The flights a solve makes, trial after trial. A solve flies one mission dozens of times with a
// value or two changed, so its plan is built once and its stages rewritten in place per trial (no
// allocation, no copy of the environment). And a secant target's converged value is flown once
// more as its last trial: when that trial went from launch over every stage, the final flight of
// a sweep case (bare states) would be it again, bit for bit (a flight is a pure function of its
// plan and start), so the trial's stage ends are kept and the final flight takes them instead.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "flight/flight_outcome.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "physics/eci_state.h"
#include "physics/state.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

// A flight's point as the summary records it: the state with its time from launch and its mass,
// and in the 3-D model its position, inertial velocity and ground track.
StateRecord state_record(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double time_s,
                         const State& state);
StateRecord state_record(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double time_s,
                         const EciState& state);

// The record of where a flight ended (the end of its last stage, or where it stopped).
StateRecord end_record(const FlightPlan& plan, const FlightOutcome& outcome);

class TrialFlights {
 public:
  // `mission` must outlive this; `stages` is the mission's stages as the solve starts.
  TrialFlights(const MissionSettings& mission, const std::vector<StageSettings>& stages);

  // Flies `stages` (as many as the mission's) over stages first..last from `start`, without an
  // observer, as fly_stages does with make_flight_plan(mission, stages).
  FlightOutcome fly(const std::vector<StageSettings>& stages, std::size_t first, std::size_t last,
                    const FlightStart& start);

  // The stage ends (one StateRecord per stage) of the flight from launch over every stage with
  // `stages`, when the last flight flown was that one and it succeeded; else nullptr. Valid until
  // the next call of fly().
  const std::vector<StateRecord>* stage_ends_from_launch(const std::vector<StageSettings>& stages);

  // The altitude at the end of stage `index` as last flown: kept only when the mission asks for it
  // (a planar target with an orbit goal takes Eq. (25)-(26)'s y1 from its rotation stage), NaN else.
  double end_altitude_m(std::size_t index) const { return end_altitudes_m_.empty() ? std::nan("") : end_altitudes_m_[index]; }

  const FlightPlan& plan() const { return plan_; }

 private:
  FlightPlan plan_;                          // the mission's, stages rewritten per flight
  std::vector<StateRecord> stage_ends_;      // of the last flight, when it was from launch over every stage
  std::vector<PlannedStage> stage_ends_of_;  // the stages that flight had; empty: none kept
  std::vector<double> end_altitudes_m_;      // per stage, when kept (see end_altitude_m)
};

}  // namespace ascent
