// The apex of a vertical flight. With no tilt and no pitch-over psi stays pi/2 exactly
// (flight/pitch_over.h) and v, a speed, runs down through 0 where the vehicle stops and falls
// back. Eq. (16) - (20) describe the fall with v >= 0 and psi = -pi/2; carried on past the apex
// with v < 0 and psi = pi/2 they would keep subtracting D/M, so drag would push the falling vehicle
// down instead of holding it back. The flight loops locate v = 0 (falling) as a stopping event and
// turn the velocity there; launch (v = 0 on the ground, rising) is no crossing.
#pragma once

#include <cmath>
#include <limits>

#include "flight/flight_model.h"
#include "physics/loss_budget.h"
#include "physics/state.h"

namespace ascent {

// Only a vertical flight reaches v = 0: any other keeps its horizontal speed. Off the vertical
// the apex event has no side (NaN), so a coarse step that overshoots to v < 0 there is not taken
// for an apex, and a turn, which would send the vehicle back the way it came, never happens
// there. 1e-9 rad forgives what an interpolant between two exactly vertical states rounds to.
inline bool is_vertical(const State& s) { return std::fabs(std::fabs(s.flight_path_angle_rad) - M_PI / 2.0) <= 1e-9; }

inline double apex_event_value(const State& s) {
  return is_vertical(s) ? s.speed_m_s : std::numeric_limits<double>::quiet_NaN();
}

// A state the integrator hands back just past an apex.
inline bool past_apex(const State& s) { return s.speed_m_s < 0.0 && is_vertical(s); }

// The velocity vector through zero: the speed keeps its size, the direction reverses (psi - pi,
// or psi + pi below the horizontal), which is -pi/2 exactly from pi/2. The event lands just past
// the root, where v is a rounding-sized negative number: its size is the speed already regained.
inline void turn_at_apex(State& s) {
  s.speed_m_s = std::fabs(s.speed_m_s);
  s.flight_path_angle_rad += s.flight_path_angle_rad > 0.0 ? -M_PI : M_PI;
}
inline void turn_at_apex(BudgetedState& x) { turn_at_apex(x.state); }
// The 3-D model has no apex to turn at: its velocity is a vector that passes through 0 on its own
// (and its planar view's speed, a norm, never goes negative, so past_apex never holds there).
inline void turn_at_apex(EciState&) {}
inline void turn_at_apex(BudgetedEciState&) {}

// What an observer sees of a state: a state just past the apex, which the flight loop turns as
// soon as the integrator hands it back, already turned, so no row shows a negative speed.
template <class X>
X shown_turned(const FlightPlan& plan, const X& x) {
  if (!past_apex(flight_view(plan, x))) return x;
  X turned = x;
  turn_at_apex(turned);
  return turned;
}

}  // namespace ascent
