// The report's fixed mesh meeting a stopping event (flight/discontinuities.h,
// add_stopping_events): the apex of a vertical flight or the ground. A mesh step that ends past
// either is redone by the event stepper of split_at_events (integrate/rk4_events.h), which lands
// on the crossing with the step's own fourth-order interpolant, so the impact is reported at
// altitude 0 and not at the first mesh point below the ground, and the apex turns the velocity
// where v = 0 (flight/apex.h) before the step carries on to its mesh point. Steps that cross
// neither are left to rk4_step alone: the report's flights stay bit for bit the listing's.
#pragma once

#include <cstddef>
#include <vector>

#include "base/termination.h"
#include "flight/apex.h"
#include "flight/flight_model.h"
#include "flight/flight_plan.h"
#include "integrate/event_location.h"
#include "integrate/rk4_events.h"
#include "physics/loss_budget.h"
#include "physics/state.h"

namespace ascent {

template <class X>
struct MeshLanding {
  // ok: x is the state at the step's mesh point; ground_impact: t and x where the altitude
  // reaches 0; non_finite_state: t and x the last good point.
  Termination termination = Termination::ok;
  double t = 0.0;
  X x{};
  std::size_t events = 0;  // events landed on
};

// Redoes the mesh step from (t, x) to t_next with `events` (the stopping events, `apex` the
// index of the apex among them). observe(t, x) sees the apex, turned.
template <class X, class System, class Observer>
MeshLanding<X> land_on_mesh_step(const FlightPlan& plan, const System& rhs, double t, const X& x, double t_next,
                                 const std::vector<Event<X>>& events, std::size_t apex, Observer&& observe) {
  Rk4EventStepper stepper;
  MeshLanding<X> out;
  out.t = t;
  out.x = x;
  const auto finite = [](const X& s) { return flight_finite(s); };
  const auto quiet = [](double, const X&) {};
  while (out.t < t_next) {
    const Rk4EventResult<X> r = stepper.step(rhs, out.t, out.x, t_next, quiet, events, finite);
    out.events = stepper.stats().events_located;
    out.t = r.t;
    out.x = r.x;
    if (r.status == Rk4EventStatus::non_finite_state) {
      out.termination = Termination::non_finite_state;
      return out;
    }
    if (r.status == Rk4EventStatus::too_many_pieces) {
      out.termination = Termination::integration_failed;
      return out;
    }
    if (r.status != Rk4EventStatus::stopped_at_event) break;
    bool at_apex = false;
    for (const EventHit& hit : r.events) {
      if (hit.time != out.t) continue;
      if (hit.index != apex) {
        out.termination = Termination::ground_impact;
        return out;
      }
      at_apex = true;
    }
    if (at_apex) {
      turn_at_apex(out.x);
      observe(out.t, out.x);
    }
  }
  // What the events could not see, as their sides start at 0 on the ground and at rest: a step
  // from such a point that ends below the ground, or reversed.
  if (flight_view(plan, out.x).altitude_m < 0.0) out.termination = Termination::ground_impact;
  else if (past_apex(flight_view(plan, out.x))) turn_at_apex(out.x);
  return out;
}

}  // namespace ascent
