// What the flight loops (flight/fly_on_mesh.h, flight/fly_with_events.h) ask of an integrated
// state, for either flight model: the planar State (and BudgetedState), or the 3-D EciState (and
// BudgetedEciState) of physics/rotating_earth.h. The loops are written once against these.
//  * flight_view(plan, x): the planar quantities the loops test (speed, flight-path angle,
//    altitude): the State itself, or the 3-D state's air-relative view;
//  * flight_derivative(plan, stage, t, x): the right-hand side;
//  * flight_finite(x): whether the integrated part is finite;
//  * eci(x): the 3-D state, for what only the 3-D model does (its vertical rise).
#pragma once

#include <type_traits>

#include "flight/flight_plan.h"
#include "physics/eci_state.h"
#include "physics/loss_budget.h"
#include "physics/rotating_earth.h"
#include "physics/state.h"

namespace ascent {

inline const State& flight_view(const FlightPlan& /*plan*/, const State& x) { return x; }
inline const State& flight_view(const FlightPlan& /*plan*/, const BudgetedState& x) { return x.state; }
inline State flight_view(const FlightPlan& plan, const EciState& x) { return eci_planar_view(plan.environment, x); }
inline State flight_view(const FlightPlan& plan, const BudgetedEciState& x) {
  return eci_planar_view(plan.environment, x.state);
}

inline State flight_derivative(const FlightPlan& plan, const StageModel& stage, double t, const State& x) {
  return equations_of_motion(stage, plan.environment, t, x);
}
inline BudgetedState flight_derivative(const FlightPlan& plan, const StageModel& stage, double t,
                                       const BudgetedState& x) {
  return flight_derivative(stage, plan.environment, t, x);
}
inline EciState flight_derivative(const FlightPlan& plan, const StageModel& stage, double t, const EciState& x) {
  return eci_equations_of_motion(stage, plan.environment, plan.frame, t, x);
}
inline BudgetedEciState flight_derivative(const FlightPlan& plan, const StageModel& stage, double t,
                                          const BudgetedEciState& x) {
  return eci_budget_derivative(stage, plan.environment, plan.frame, t, x);
}

inline bool flight_finite(const State& x) { return is_finite(x); }
inline bool flight_finite(const BudgetedState& x) { return is_finite(x.state); }
inline bool flight_finite(const EciState& x) { return is_finite(x); }
inline bool flight_finite(const BudgetedEciState& x) { return is_finite(x.state); }

// One template for the four state types, const or not: the EciState inside, or null for a planar
// state (EciState* or const EciState*, as x is).
template <class X>
auto eci(X& x) {
  using Eci = std::conditional_t<std::is_const_v<X>, const EciState, EciState>;
  using Bare = std::remove_const_t<X>;
  static_assert(std::is_same_v<Bare, State> || std::is_same_v<Bare, BudgetedState> ||
                    std::is_same_v<Bare, EciState> || std::is_same_v<Bare, BudgetedEciState>,
                "eci(x): a flight state");
  if constexpr (std::is_same_v<Bare, EciState>) {
    return static_cast<Eci*>(&x);
  } else if constexpr (std::is_same_v<Bare, BudgetedEciState>) {
    return static_cast<Eci*>(&x.state);
  } else {
    return static_cast<Eci*>(nullptr);
  }
}

// The 3-D state a flight outcome keeps (flight/flight_outcome.h); planar flights keep none.
template <class X>
EciState eci_or_none(const X& x) {
  const EciState* s = eci(x);
  return s != nullptr ? *s : EciState{};
}

// The 3-D vertical rise ends at the stage time the plan gives (the first tilt window's start, an
// attitude stage's start): called where a step or segment ends at or past it. The planar model's
// rise is psi == pi/2 itself, which Eq. (17) ends on its own.
template <class X>
void end_vertical_rise_if_due(const StageModel& stage, double stage_time_s, X& x) {
  if (EciState* s = eci(x); s != nullptr && s->rising() && stage_time_s >= stage.vertical_until_s) s->vertical_rise = 0.0;
}

}  // namespace ascent
