// The loads at a point of flight that `events` reports and an optimisation may bound: the dynamic
// pressure and the sensed acceleration (what an accelerometer reads: thrust, drag and lift over
// the mass, gravity excluded). The final flight's rows and the optimiser's trial flights take
// them from here, so a path constraint bounds exactly the maximum the summary reports.
#pragma once

#include <cstddef>

#include "base/standard_gravity.h"
#include "flight/flight_plan.h"
#include "physics/eci_state.h"
#include "physics/forces.h"
#include "physics/rotating_earth.h"
#include "physics/state.h"

namespace ascent {


// The planar model: thrust along the axis (at alpha to the flight path), drag against the flight
// path, lift across it.
double sensed_acceleration_m_s2(const ForceSample& f, double mass_kg);

struct FlightLoads {
  double dynamic_pressure_pa = 0.0;
  double acceleration_m_s2 = 0.0;
};

FlightLoads flight_loads(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double mass_kg,
                         const State& state);
FlightLoads flight_loads(const FlightPlan& plan, std::size_t stage_index, double stage_time_s, double mass_kg,
                         const EciState& state);

}  // namespace ascent
