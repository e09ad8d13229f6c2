// Flying stages of motion: the plan's integrator over each stage, from a given state. The flight
// is a pure function of the plan and the starting state; an observer sees each row (a stage's
// start, then the points the integrator reports) and may not change anything.
//  * rk4 (the report's): the fixed mesh h = TBD / NI per stage (flight/fly_on_mesh.h);
//  * rk4 with split_at_events, and dopri5: steps never straddle a discontinuity of the
//    right-hand side (flight/fly_with_events.h).
#pragma once

#include <cstddef>
#include <type_traits>

#include "flight/flight_derivative.h"
#include "flight/flight_model.h"
#include "flight/flight_outcome.h"
#include "flight/flight_plan.h"
#include "flight/fly_on_mesh.h"
#include "flight/fly_with_events.h"
#include "flight/lift_off.h"

namespace ascent {

// Flies stages first..last (inclusive) from `start`, the state at the start of stage `first`.
// Stops at the first failure: no lift-off (flight/lift_off.h), mass running out, a non-finite state, altitude below zero after
// lift-off (the vehicle starts on the ground, so any negative altitude is an impact), or an
// adaptive integration that cannot meet its tolerance. X is the integrated state: State, or
// BudgetedState to carry the loss integrals along (the State part is the same either way); `end`,
// if given, receives the X at the end of the last stage flown. The observer is called as
// observe(stage_index, stage_time_s, time_s, x).
template <class X, class Observer>
FlightOutcome fly_stages(const FlightPlan& plan, std::size_t first, std::size_t last, const X& start,
                         Observer&& observe, X* end = nullptr) {
  if (fails_to_lift_off(plan, first, start)) return no_lift_off(plan, first, start);
  // Guidance lands its cutoff as an event: the loops that do (flight/fly_with_events.h).
  if (plan.integrator.method == IntegratorMethod::rk4 && !plan.integrator.split_at_events && !plan.guidance) {
    if constexpr (std::is_same_v<X, State>) {
      if (flies_report_models(plan)) return fly_on_mesh(plan, first, last, start, observe, end, Rally6PlanarDerivative{});
    }
    return fly_on_mesh(plan, first, last, start, observe, end, PlanDerivative{});
  }
  return fly_with_events(plan, first, last, start, observe, end);
}

// Where a flight starts, in either model: at launch, or a state stored at a stage's start (the
// solver's STORE). The 3-D launch state depends on the plan (the pad, the Earth's rate), so "at
// launch" is said, not written out.
struct FlightStart {
  bool at_launch = true;
  State state = launch_state();  // planar
  EciState eci;                  // rotating_earth

  static FlightStart stored(const FlightOutcome& outcome) { return {false, outcome.state, outcome.eci}; }
};

// The plan's model flown from `start`: the planar State or the 3-D EciState (or, with `budget`,
// their BudgetedState forms; `end` receives the budget at the end). The observer is called with
// the state type flown, so it is a generic callable.
template <class Observer>
FlightOutcome fly_model(const FlightPlan& plan, std::size_t first, std::size_t last, const FlightStart& start,
                        Observer&& observe) {
  if (plan.model == FlightModel::rotating_earth) {
    const EciState x = start.at_launch ? eci_launch_state(plan.environment, plan.frame) : start.eci;
    return fly_stages(plan, first, last, x, observe);
  }
  return fly_stages(plan, first, last, start.at_launch ? launch_state() : start.state, observe);
}

template <class Observer>
FlightOutcome fly_model_with_budget(const FlightPlan& plan, std::size_t first, std::size_t last,
                                    const FlightStart& start, Observer&& observe, LossIntegrals& losses) {
  if (plan.model == FlightModel::rotating_earth) {
    BudgetedEciState end;
    const EciState x = start.at_launch ? eci_launch_state(plan.environment, plan.frame) : start.eci;
    const FlightOutcome outcome = fly_stages(plan, first, last, BudgetedEciState{x, {}}, observe, &end);
    losses = end.losses;
    return outcome;
  }
  BudgetedState end;
  const FlightOutcome outcome =
      fly_stages(plan, first, last, BudgetedState{start.at_launch ? launch_state() : start.state, {}}, observe, &end);
  losses = end.losses;
  return outcome;
}

}  // namespace ascent
