#include "solve/solve_mission.h"

#include <algorithm>

#include <fmt/format.h>

#include "physics/state.h"
#include "solve/final_flight.h"
#include "solve/flight_failure.h"
#include "solve/newton_target.h"
#include "solve/optimize.h"
#include "solve/payload_capability.h"
#include "solve/secant_target.h"
#include "solve/trial.h"
#include "solve/trial_flights.h"

namespace ascent {

Summary solve_mission(const MissionSettings& mission, const SolveObservers& observers) {
  // The payload capability solves this whole pipeline once per payload (without the block).
  if (mission.capability) return solve_payload_capability(mission, observers);
  if (mission.optimize) return solve_optimization(mission, observers);
  Summary summary;
  summary.mission = mission.name;
  summary.flight_model = mission.flight.model;
  std::vector<StageSettings> stages = mission.stages;

  StoredState stored;
  TrialFlights flights(mission, stages);
  for (std::size_t k = 0; k < mission.targets.size(); ++k) {
    const TargetSettings& target = mission.targets[k];
    std::size_t first = target.vary.front().parameter.stage_index;  // the first stage its values affect
    for (const TargetVariable& v : target.vary) first = std::min(first, v.parameter.stage_index);
    if (first > stored.stage_index) {
      const FlightOutcome outcome = flights.fly(stages, stored.stage_index, first - 1, stored.start);
      if (outcome.termination != Termination::ok) {
        fail_flight(summary, mission, outcome, fmt::format(", flying to where target {} starts", k + 1));
        return summary;
      }
      stored = {first, FlightStart::stored(outcome)};
    }
    TargetTrials trials(mission, k, stages, stored, flights);
    const bool solved = target.method == TargetMethod::secant
                            ? solve_secant_target(mission, k, trials, observers, summary)
                            : solve_newton_target(mission, k, trials, observers, summary);
    if (!solved) {
      if (summary.impact) add_stage_ends_before_impact(mission, trials.stages(), summary);
      return summary;
    }
    trials.set_converged(summary.targets.back().values, stages);
  }

  // The final flight, from launch, with every converged value in place.
  fly_final_flight(mission, stages, flights, observers, summary);
  return summary;
}

}  // namespace ascent
