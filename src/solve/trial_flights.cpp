#include "solve/trial_flights.h"

#include <cstdint>
#include <cstring>

#include "flight/fly.h"

namespace ascent {
namespace {

bool is_launch_state(const State& s) {
  const State launch = launch_state();
  return std::memcmp(&s, &launch, sizeof s) == 0;  // bit for bit: a -0 start is not the launch
}

}  // namespace

StateRecord state_record(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double time_s,
                         const State& state) {
  const StageModel& stage = plan.stages[stage_index].model;
  return {time_s,         state.speed_m_s, state.flight_path_angle_rad, state.altitude_m, state.range_m,
          stage.initial_mass_kg - stage.mass_flow_kg_s * stage_time_s};
}

TrialFlights::TrialFlights(const MissionSettings& mission, const std::vector<StageSettings>& stages)
    : plan_(make_flight_plan(mission, stages)), stage_ends_(stages.size()) {
  stage_ends_of_.reserve(stages.size());
}

FlightOutcome TrialFlights::fly(const std::vector<StageSettings>& stages, std::size_t first, std::size_t last,
                                const State& start) {
  rewrite_stages(plan_, stages);
  stage_ends_of_.clear();
  if (!(first == 0 && last + 1 == stages.size() && is_launch_state(start))) {
    return fly_stages(plan_, first, last, start, NoFlightObserver{});
  }
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const State& x) {
    stage_ends_[i] = state_record(plan_, i, stage_time_s, time_s, x);
  };
  const FlightOutcome outcome = fly_stages(plan_, first, last, start, observe);
  if (outcome.termination == Termination::ok) stage_ends_of_ = plan_.stages;  // assignment: no allocation after the first
  return outcome;
}

const std::vector<StateRecord>* TrialFlights::stage_ends_from_launch(const std::vector<StageSettings>& stages) {
  if (stage_ends_of_.empty()) return nullptr;
  rewrite_stages(plan_, stages);
  return same_stages(plan_.stages, stage_ends_of_) ? &stage_ends_ : nullptr;
}

}  // namespace ascent
