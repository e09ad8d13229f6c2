// No lift-off: a flight that starts at rest on the ground (the launch state) whose thrust does
// not beat its weight. Eq. (16) at v = 0 gives dv/dt = T/M - g (drag is zero at rest); with that
// not positive the vehicle never rises. On the mesh it would sink below the ground in the first
// step and be called a ground impact, or, with thrust exactly equal to weight, sit on the pad for
// the whole flight and end "ok" at altitude 0. The loader rejects such a mission as written; a
// target's trial (varying a thrust, a mass or a thrust ratio) can still produce one.
#pragma once

#include <cstddef>

#include "flight/flight_outcome.h"
#include "flight/flight_plan.h"
#include "physics/loss_budget.h"

namespace ascent {

template <class X>
bool fails_to_lift_off(const FlightPlan& plan, std::size_t first, const X& start) {
  const State& at = flight_state(start);
  if (!(at.speed_m_s == 0.0 && at.altitude_m == 0.0)) return false;  // not at rest on the ground
  return !(flight_state(flight_derivative(plan.stages[first].model, plan.environment, 0.0, start)).speed_m_s > 0.0);
}

// The outcome of such a flight: stopped at the start of stage `first`, before any step.
template <class X>
FlightOutcome no_lift_off(const FlightPlan& plan, std::size_t first, const X& start) {
  FlightOutcome outcome;
  outcome.termination = Termination::no_lift_off;
  outcome.stage_index = first;
  outcome.time_s = plan.stages[first].start_time_s;
  outcome.state = flight_state(start);
  return outcome;
}

}  // namespace ascent
