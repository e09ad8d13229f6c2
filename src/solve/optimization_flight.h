// One flight of an optimisation: the mission at a point flown from launch over every stage, and
// what the objective and the constraints read from it. It is the trial of a target (the same
// plan, integrator and stage ends: solve/trial_flights.h), measured at several stage ends and,
// for a flight limit, at every row as `events` measures the final flight (solve/flight_loads.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/termination.h"
#include "settings/mission_settings.h"

namespace ascent {

struct OptimizationMeasure {
  std::optional<Termination> failure;  // why the flight failed (never ok); none: it flew
  std::string failure_reason;
  double objective = 0.0;               // SI
  // Per constraint, in order: the goal quantity at its stage's end, or the flight's maximum.
  std::vector<double> constraint_values;

  bool flew() const { return !failure; }
};

// `mission` is the optimised mission at the point (solve/optimization_point.h); its optimize
// block says what to measure.
OptimizationMeasure measure_optimization_flight(const MissionSettings& mission);

// The objective's name as reports show it: final_mass, final_time, payload, or the goal's key.
std::string objective_name(const OptimizeObjective& objective);

// A constraint's goal key as reports name it: the goal's ("perigee_altitude"), or
// max_dynamic_pressure / max_acceleration for a flight limit.
std::string constraint_goal_name(const OptimizeConstraint& constraint);

}  // namespace ascent
