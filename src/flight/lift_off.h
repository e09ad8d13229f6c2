// No lift-off: a flight that starts at rest on the ground (the launch state) whose thrust does
// not beat its weight. Eq. (16) at v = 0 gives dv/dt = T/M - g (drag is zero at rest); with that
// not positive the vehicle never rises. On the mesh it would sink below the ground in the first
// step and be called a ground impact, or, with thrust exactly equal to weight, sit on the pad for
// the whole flight and end "ok" at altitude 0. The loader rejects such a mission as written; a
// target's trial (varying a thrust, a mass or a thrust ratio) can still produce one.
#pragma once

#include <cstddef>

#include "flight/flight_outcome.h"
#include <cmath>

#include "flight/flight_model.h"
#include "flight/flight_plan.h"
#include "physics/loss_budget.h"

namespace ascent {

template <class X>
bool fails_to_lift_off(const FlightPlan& plan, std::size_t first, const X& start) {
  const State at = flight_view(plan, start);
  // On the ground: altitude 0, exactly in the planar model and on the 3-D pad (launch_frame puts
  // it at |r0| == R); the 3-D test keeps a micrometre of slack for a start written by hand.
  const bool on_ground = eci(start) != nullptr ? std::fabs(at.altitude_m) <= 1e-6 : at.altitude_m == 0.0;
  // At rest on the ground: in 3-D, v - omega x r = 0, which the view's air-relative speed is only
  // without a wind (a wind at the pad moves the air past a vehicle at rest).
  const double ground_speed_m_s =
      eci(start) != nullptr ? norm(ground_velocity(plan.environment, *eci(start))) : at.speed_m_s;
  if (!(ground_speed_m_s == 0.0 && on_ground)) return false;  // not at rest on the ground
  const X d = flight_derivative(plan, plan.stages[first].model, 0.0, start);
  if (const EciState* s = eci(start)) {
    // At rest in the turning frame the Coriolis term is 0: what lifts is the radial part of the
    // acceleration less the centrifugal one.
    const Vec3 omega = earth_rate(plan.environment);
    const Vec3 relative = eci(d)->velocity_m_s - cross(omega, cross(omega, s->position_m));
    return !(dot(relative, unit(s->position_m)) > 0.0);
  }
  return !(flight_view(plan, d).speed_m_s > 0.0);
}

// The outcome of such a flight: stopped at the start of stage `first`, before any step.
template <class X>
FlightOutcome no_lift_off(const FlightPlan& plan, std::size_t first, const X& start) {
  FlightOutcome outcome;
  outcome.termination = Termination::no_lift_off;
  outcome.stage_index = first;
  outcome.time_s = plan.stages[first].start_time_s;
  outcome.state = flight_view(plan, start);
  outcome.eci = eci_or_none(start);
  return outcome;
}

}  // namespace ascent
