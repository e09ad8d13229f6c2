// A hand-built optimise mission and the result an optimiser could report for it, shared by the
// output, CLI and sweep tests. Not flown: every number is chosen by hand so that its printed forms
// are exact (0.25 km from 250 m; accelerations a power of two times 9.80665 m/s^2, so that 8 g
// and 1/1024 g come back exactly).
#pragma once

#include <cmath>

#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent::testing {

constexpr double kG0 = 9.80665;  // m/s^2 per g

// burn1 then coast1; maximize final_mass over burn1.duration (s) and burn1.tilt.amplitude (rad/s);
// four constraints, one of each form: an equality, a bound, and the two flight limits.
inline MissionSettings optimise_mission() {
  MissionSettings mission;
  mission.name = "unit-optimise";
  StageSettings burn;
  burn.id = "burn1";
  burn.duration_s = 120.0;
  burn.initial_mass_kg = 180000.0;
  burn.mass_flow_kg_s = 1000.0;
  burn.vacuum_thrust_n = 3.0e6;
  burn.diameter_m = 3.0;
  burn.intervals = 40;
  burn.tilt = TiltSettings{-0.001, 10.0, 25.0};
  StageSettings coast;
  coast.id = "coast1";
  coast.duration_s = 10.0;
  coast.initial_mass_kg = 60000.0;
  coast.diameter_m = 3.0;
  coast.intervals = 10;
  mission.stages = {burn, coast};

  OptimizeSettings optimize;
  optimize.objective.maximize = true;
  optimize.objective.kind = ObjectiveKind::final_mass;
  optimize.vary = {{"burn1.duration", 120.0, 100.0, 130.0}, {"burn1.tilt.amplitude", -0.001, -0.01, 0.0}};
  OptimizeConstraint sma;
  sma.form = OptimizeConstraint::Form::equal;
  sma.goal = GoalKind::semi_major_axis;
  sma.at_stage_index = 1;
  sma.value = 6700000.0;
  sma.tolerance = 1000.0;
  OptimizeConstraint perigee;
  perigee.form = OptimizeConstraint::Form::bounded;
  perigee.goal = GoalKind::perigee_altitude;
  perigee.at_stage_index = 1;
  perigee.min = 180000.0;
  perigee.tolerance = 1.0;
  OptimizeConstraint q;
  q.form = OptimizeConstraint::Form::limit;
  q.limit = FlightLimit::max_dynamic_pressure;
  q.value = 60000.0;
  q.tolerance = 0.06;
  OptimizeConstraint acceleration;
  acceleration.form = OptimizeConstraint::Form::limit;
  acceleration.limit = FlightLimit::max_acceleration;
  acceleration.value = 8.0 * kG0;
  acceleration.tolerance = kG0 / 1024.0;
  optimize.constraints = {sma, perigee, q, acceleration};
  mission.optimize = optimize;
  return mission;
}

// An optimum of optimise_mission(): burn1.duration at its upper bound, every constraint met.
inline OptimizationResult optimal_result() {
  OptimizationResult result;
  result.status = "optimal";
  result.objective = "final_mass";
  result.maximize = true;
  result.objective_value = 7480.25;
  result.iterations = 12;
  result.evaluations = 340;
  result.seconds_per_flight = 0.0021;  // never in a data file
  result.variables = {{"burn1.duration", 130.0, 100.0, 130.0, true}, {"burn1.tilt.amplitude", -0.0075, -0.01, 0.0, false}};
  result.constraints = {{"coast1", "semi_major_axis", 6700250.0, 250.0, 1000.0},
                        {"coast1", "perigee_altitude", 185000.0, 0.0, 1.0},
                        {"", "max_dynamic_pressure", 59000.0, 0.0, 0.06},
                        {"", "max_acceleration", 4.0 * kG0, 0.0, kG0 / 1024.0}};
  // The multipliers: 0.5 kg per km of semi-major axis (-0.0005 kg/m), 2 kg per km of perigee
  // floor; the two limits are inactive; the duration at its max is worth 1.5 kg/s.
  result.kkt_residual = 2.5e-6;
  result.variables[0].multiplier = 1.5;
  result.constraints[0].multiplier = -0.0005;
  result.constraints[1].multiplier = -0.002;
  return result;
}

// The summary of a solve that found it; the final flight's state as the sweep rows read it.
inline Summary optimal_summary() {
  Summary summary;
  summary.mission = "unit-optimise";
  summary.optimization = optimal_result();
  summary.stages.push_back({"burn1", {130.0, 2181.5, 0.75, 45250.0, 30500.0, 50000.0}});
  summary.stages.push_back({"coast1", {140.0, 2100.25, 0.5, 64000.0, 52000.0, 7480.25}});
  summary.final = summary.stages.back().end;
  return summary;
}

// No feasible point: the least infeasible one misses the perigee floor by 2 km.
inline Summary infeasible_summary() {
  Summary summary;
  summary.mission = "unit-optimise";
  summary.termination = Termination::infeasible;
  OptimizationResult result = optimal_result();
  result.status = "infeasible";
  result.constraints[1].value = 178000.0;
  result.constraints[1].violation = 2000.0;
  // No converged point: no multipliers.
  result.kkt_residual = std::nan("");
  result.variables[0].multiplier.reset();
  for (OptimizationConstraint& c : result.constraints) c.multiplier = std::nan("");
  summary.optimization = result;
  return summary;
}

}  // namespace ascent::testing
