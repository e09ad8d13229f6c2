#include "solve/optimization_flight.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "loader/field_table.h"
#include "solve/flight_failure.h"
#include "solve/flight_loads.h"
#include "solve/goal_point.h"
#include "solve/located_peaks.h"
#include "solve/trial_flights.h"

namespace ascent {
namespace {

bool has_limits(const OptimizeSettings& settings) {
  return std::any_of(settings.constraints.begin(), settings.constraints.end(),
                     [](const OptimizeConstraint& c) { return c.form == OptimizeConstraint::Form::limit; });
}

bool reads_injection(GoalKind goal) { return loader::goal_spec(goal).reads_injection; }

// The goal quantity at the end of stage `at`; the injection is computed only for a goal that reads it.
double goal_at(const MissionSettings& mission, const std::vector<StateRecord>& ends, GoalKind goal, std::size_t at) {
  GoalPoint point{ends[at], {}};
  if (reads_injection(goal) && mission.launch_site) {
    point.injection = injection_at_end(mission, ends[at], ends[mission.launch_site->rotation_stage_index].altitude_m);
  }
  return loader::goal_spec(goal).of(point);
}

}  // namespace

std::string objective_name(const OptimizeObjective& objective) {
  switch (objective.kind) {
    case ObjectiveKind::final_mass: return "final_mass";
    case ObjectiveKind::final_time: return "final_time";
    case ObjectiveKind::payload: return "payload";
    case ObjectiveKind::goal: return std::string(loader::goal_spec(objective.goal).key);
  }
  return "objective";
}

std::string constraint_goal_name(const OptimizeConstraint& constraint) {
  if (constraint.form != OptimizeConstraint::Form::limit) return std::string(loader::goal_spec(constraint.goal).key);
  return constraint.limit == FlightLimit::max_dynamic_pressure ? "max_dynamic_pressure" : "max_acceleration";
}

OptimizationMeasure measure_optimization_flight(const MissionSettings& mission) {
  const OptimizeSettings& settings = mission.optimize.value();
  const FlightPlan plan = make_flight_plan(mission, mission.stages);
  const bool limits = has_limits(settings);
  std::vector<StateRecord> ends(mission.stages.size());
  // The limits' maxima, located within steps (solve/located_peaks.h), as the final flight's
  // `events` locates them: a bound holds on the maximum the summary reports.
  LocatedPeaks<State> planar(plan);
  LocatedPeaks<EciState> spatial(plan);
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const auto& x) {
    // A guided burn ends where guidance cuts it off: its last row, whatever its time.
    const bool at_end = stage_time_s == plan.stages[i].duration_s || (plan.guidance && plan.guidance->guides(i));
    if (at_end) ends[i] = state_record(plan, i, stage_time_s, time_s, x);
    if (!limits) return;
    if constexpr (std::is_same_v<std::decay_t<decltype(x)>, State>) {
      planar.observe(i, stage_time_s, time_s, x);
    } else {
      spatial.observe(i, stage_time_s, time_s, x);
    }
  };
  const FlightOutcome outcome = fly_model(plan, 0, mission.stages.size() - 1, FlightStart{}, observe);
  const bool spatial_model = mission.flight.model == FlightModel::rotating_earth;
  FlightLoads peak;
  peak.dynamic_pressure_pa = (spatial_model ? spatial.dynamic_pressure() : planar.dynamic_pressure()).value;
  peak.acceleration_m_s2 = (spatial_model ? spatial.acceleration() : planar.acceleration()).value;

  OptimizationMeasure measure;
  if (outcome.termination != Termination::ok) {
    measure.failure = outcome.termination;
    measure.failure_reason = trial_failure_text(mission, outcome);
    return measure;
  }
  const OptimizeObjective& objective = settings.objective;
  switch (objective.kind) {
    case ObjectiveKind::final_mass: measure.objective = ends.back().mass_kg; break;
    case ObjectiveKind::final_time: measure.objective = ends.back().time_s; break;
    case ObjectiveKind::payload: measure.objective = mission.vehicle.value().payload_kg; break;
    case ObjectiveKind::goal: measure.objective = goal_at(mission, ends, objective.goal, objective.at_stage_index); break;
  }
  for (const OptimizeConstraint& c : settings.constraints) {
    if (c.form != OptimizeConstraint::Form::limit) {
      measure.constraint_values.push_back(goal_at(mission, ends, c.goal, c.at_stage_index));
    } else {
      measure.constraint_values.push_back(c.limit == FlightLimit::max_dynamic_pressure ? peak.dynamic_pressure_pa
                                                                                       : peak.acceleration_m_s2);
    }
  }
  return measure;
}

}  // namespace ascent
