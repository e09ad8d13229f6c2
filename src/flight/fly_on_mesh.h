// Flying stages of motion on the report's fixed RK4 mesh, one mesh per stage (h = TBD / NI):
// integrator rk4 without split_at_events, bit for bit the listing's arithmetic.
#pragma once

#include <cstddef>

#include "base/interrupt.h"
#include "flight/discontinuities.h"
#include "flight/flight_outcome.h"
#include "flight/flight_plan.h"
#include "flight/mesh_landing.h"
#include "flight/pitch_over.h"
#include "integrate/rk4.h"
#include "physics/loss_budget.h"
#include "physics/state.h"

namespace ascent {

// See fly_stages (flight/fly.h). A pitch-over happens at the first mesh point where it is due
// (its time or altitude reached): on this mesh its time is rounded up to a mesh point, which is
// what the report's fixed mesh can do; split_at_events or dopri5 place it exactly. The apex of a
// vertical flight and ground impact are located within their step (flight/mesh_landing.h).
// `derivative(plan, stage model, t, x)` is the right-hand side (flight/flight_derivative.h).
template <class X, class Observer, class Derivative>
FlightOutcome fly_on_mesh(const FlightPlan& plan, std::size_t first, std::size_t last, const X& start,
                          Observer&& observe, X* end, const Derivative& derivative) {
  FlightOutcome outcome;
  X x = start;
  std::size_t evaluations = 0;
  // The apex and ground events, built only when a step crosses one: most flights never do, and
  // the list (a vector of callables) would cost every trial flight two allocations.
  FlightEventList<X> stops;
  for (std::size_t i = first; i <= last; ++i) {
    throw_if_interrupted();
    const PlannedStage& stage = plan.stages[i];
    const double h = stage.duration_s / stage.intervals;
    outcome.stage_index = i;
    outcome.time_s = stage.start_time_s;
    observe(i, 0.0, stage.start_time_s, x);
    if (pitch_over_if_due(plan, stage.start_time_s, x)) observe(i, 0.0, stage.start_time_s, x);
    end_vertical_rise_if_due(stage.model, 0.0, x);  // after a pitch-over due at the same instant

    // Mass is a known function of time: if it runs out within the stage, say when.
    const double end_mass_kg = stage.model.initial_mass_kg - stage.model.mass_flow_kg_s * stage.duration_s;
    const double burnout_s = end_mass_kg > 0.0 ? stage.duration_s : stage.model.initial_mass_kg / stage.model.mass_flow_kg_s;

    auto rhs = [&](double t, const X& s) {
      ++evaluations;
      return derivative(plan, stage.model, t, s);
    };
    for (int j = 0; j < stage.intervals; ++j) {
      // Interrupts (base/interrupt.h) inside the flight too: a stage may have 10^6 steps.
      if ((j & 1023) == 1023) throw_if_interrupted();
      const double t = j * h;
      const double t_next = j + 1 == stage.intervals ? stage.duration_s : (j + 1) * h;
      outcome.counts.rhs_evaluations = evaluations;
      if (t_next >= burnout_s && end_mass_kg <= 0.0) {
        outcome.termination = Termination::mass_exhausted;
        outcome.time_s = stage.start_time_s + burnout_s;
        outcome.state = flight_view(plan, x);
        outcome.eci = eci_or_none(x);
        return outcome;
      }
      X next = rk4_step(rhs, t, x, h);
      outcome.counts.rhs_evaluations = evaluations;
      if (!flight_finite(next)) {
        outcome.termination = Termination::non_finite_state;
        outcome.time_s = stage.start_time_s + t_next;
        outcome.state = flight_view(plan, x);
        outcome.eci = eci_or_none(x);
        return outcome;
      }
      if (past_apex(flight_view(plan, next)) || flight_view(plan, next).altitude_m < 0.0) {
        // The step ended past the apex or below the ground: redo it landing on the crossing.
        if (stops.events.empty()) add_stopping_events(plan, stops);
        const auto observe_apex = [&](double at, const X& s) { observe(i, at, stage.start_time_s + at, s); };
        const MeshLanding<X> landing = land_on_mesh_step(plan, rhs, t, x, t_next, stops.events, stops.apex, observe_apex);
        outcome.counts.rhs_evaluations = evaluations;
        outcome.counts.events += landing.events;
        if (landing.termination != Termination::ok) {
          outcome.termination = landing.termination;
          outcome.time_s = stage.start_time_s + landing.t;
          outcome.state = flight_view(plan, landing.x);
          outcome.eci = eci_or_none(landing.x);
          return outcome;
        }
        next = landing.x;
      }
      x = next;
      ++outcome.counts.steps;
      observe(i, t_next, stage.start_time_s + t_next, x);
      if (pitch_over_if_due(plan, stage.start_time_s + t_next, x))
        observe(i, t_next, stage.start_time_s + t_next, x);
      end_vertical_rise_if_due(stage.model, t_next, x);  // after a pitch-over due at the same mesh point
    }
    outcome.time_s = stage.start_time_s + stage.duration_s;
  }
  outcome.state = flight_view(plan, x);
        outcome.eci = eci_or_none(x);
  if (end != nullptr) *end = x;
  return outcome;
}

}  // namespace ascent
