#include "solve/flight_loads.h"

#include <cmath>

namespace ascent {

double sensed_acceleration_m_s2(const ForceSample& f, double mass_kg) {
  const double lift_n = f.lift_per_sin_alpha_n * std::sin(f.alpha_rad);
  const double along = f.thrust_n * std::cos(f.alpha_rad) - f.drag_n;
  const double across = f.thrust_n * std::sin(f.alpha_rad) + lift_n;
  return std::hypot(along, across) / mass_kg;
}

FlightLoads flight_loads(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double mass_kg,
                         const State& state) {
  const ForceSample f = evaluate_forces(plan.stages[stage_index].model, plan.environment, stage_time_s, state);
  return {f.dynamic_pressure_pa, sensed_acceleration_m_s2(f, mass_kg)};
}

FlightLoads flight_loads(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double,
                         const EciState& state) {
  const StageModel& stage = plan.stages[stage_index].model;
  const EciForceSample f = eci_forces(stage, plan.environment, plan.frame, stage_time_s, state,
                                      rises_vertically(stage, stage_time_s, state));
  return {f.dynamic_pressure_pa, norm(f.specific_force)};
}

}  // namespace ascent
