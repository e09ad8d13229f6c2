#include "solve/trial_flights.h"

#include <cmath>

#include "loader/field_table.h"

namespace ascent {
namespace {

double mass_at(const FlightPlan& plan, std::size_t stage_index, double stage_time_s) {
  const StageModel& stage = plan.stages[stage_index].model;
  return stage.initial_mass_kg - stage.mass_flow_kg_s * stage_time_s;
}

// Whether a planar target reads an orbit goal: its y1 must then be known to every trial.
bool keeps_end_altitudes(const MissionSettings& mission) {
  if (mission.flight.model != FlightModel::planar) return false;
  for (const TargetSettings& target : mission.targets)
    for (const TargetGoal& goal : target.goals)
      if (loader::goal_spec(goal.kind).reads_injection) return true;
  return false;
}

// What a trial's observer keeps at a stage's end, out of line: the flight loop calls the observer
// at every step, and with only the observer's one test left it inlines the test instead of making
// 490 calls a flight.
template <class X>
[[gnu::noinline]] void keep_stage_end(const FlightPlan& plan, std::size_t i, double time_s, const X& x,
                                      std::vector<double>& end_altitudes_m, std::vector<StateRecord>* stage_ends) {
  if (!end_altitudes_m.empty()) end_altitudes_m[i] = flight_view(plan, x).altitude_m;
  if (stage_ends != nullptr) (*stage_ends)[i] = state_record(plan, i, plan.stages[i].duration_s, time_s, x);
}

}  // namespace

StateRecord state_record(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double time_s,
                         const State& state) {
  StateRecord record;
  record.time_s = time_s;
  record.speed_m_s = state.speed_m_s;
  record.flight_path_angle_rad = state.flight_path_angle_rad;
  record.altitude_m = state.altitude_m;
  record.range_m = state.range_m;
  record.mass_kg = mass_at(plan, stage_index, stage_time_s);
  return record;
}

StateRecord state_record(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double time_s,
                         const EciState& state) {
  StateRecord record;
  record.time_s = time_s;
  record.mass_kg = mass_at(plan, stage_index, stage_time_s);
  fill_eci_record(plan.environment, plan.frame, time_s, state, record);
  return record;
}

StateRecord end_record(const FlightPlan& plan, const FlightOutcome& outcome) {
  const PlannedStage& stage = plan.stages[outcome.stage_index];
  const double stage_time_s = outcome.time_s - stage.start_time_s;
  if (plan.model == FlightModel::rotating_earth)
    return state_record(plan, outcome.stage_index, stage_time_s, outcome.time_s, outcome.eci);
  return state_record(plan, outcome.stage_index, stage_time_s, outcome.time_s, outcome.state);
}

TrialFlights::TrialFlights(const MissionSettings& mission, const std::vector<StageSettings>& stages)
    : plan_(make_flight_plan(mission, stages)), stage_ends_(stages.size()) {
  stage_ends_of_.reserve(stages.size());
  if (keeps_end_altitudes(mission)) end_altitudes_m_.assign(stages.size(), std::nan(""));
}

FlightOutcome TrialFlights::fly(const std::vector<StageSettings>& stages, std::size_t first, std::size_t last,
                                const FlightStart& start) {
  rewrite_stages(plan_, stages);
  stage_ends_of_.clear();
  const bool from_launch = first == 0 && last + 1 == stages.size() && start.at_launch;
  if (!from_launch && end_altitudes_m_.empty()) return fly_model(plan_, first, last, start, NoFlightObserver{});
  // Only a stage's end is kept: every flight loop shows it last, at exactly the stage's duration
  // (the rows before it would be written and overwritten, 70 a flight on the report's mesh).
  std::vector<StateRecord>* stage_ends = from_launch ? &stage_ends_ : nullptr;
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const auto& x) {
    // A guided burn ends where guidance cuts it off: its last row, whatever its time.
    if (stage_time_s == plan_.stages[i].duration_s || (plan_.guidance && plan_.guidance->guides(i)))
      keep_stage_end(plan_, i, time_s, x, end_altitudes_m_, stage_ends);
  };
  const FlightOutcome outcome = fly_model(plan_, first, last, start, observe);
  if (from_launch && outcome.termination == Termination::ok) stage_ends_of_ = plan_.stages;  // no allocation after the first
  return outcome;
}

const std::vector<StateRecord>* TrialFlights::stage_ends_from_launch(const std::vector<StageSettings>& stages) {
  if (stage_ends_of_.empty()) return nullptr;
  rewrite_stages(plan_, stages);
  return same_stages(plan_.stages, stage_ends_of_) ? &stage_ends_ : nullptr;
}

}  // namespace ascent
