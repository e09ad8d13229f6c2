// The apex of a vertical flight. With no tilt and no pitch-over psi stays pi/2 exactly
// (flight/pitch_over.h) and v, a speed, runs down through 0 where the vehicle stops and falls
// back. Eq. (16) - (20) describe the fall with v >= 0 and psi = -pi/2; carried on past the apex
// with v < 0 and psi = pi/2 they would keep subtracting D/M, so drag would push the falling vehicle
// down instead of holding it back. The flight loops locate v = 0 (falling) as a stopping event and
// turn the velocity there; a flight off the vertical never reaches v = 0 (its horizontal speed
// remains), and launch (v = 0 on the ground, rising) is no crossing.
#pragma once

#include <cmath>

#include "physics/loss_budget.h"
#include "physics/state.h"

namespace ascent {

// The velocity vector through zero: the speed keeps its size, the direction reverses (psi - pi,
// or psi + pi below the horizontal), which is -pi/2 exactly from pi/2. The event lands just past
// the root, where v is a rounding-sized negative number: its size is the speed already regained.
inline void turn_at_apex(State& s) {
  s.speed_m_s = std::fabs(s.speed_m_s);
  s.flight_path_angle_rad += s.flight_path_angle_rad > 0.0 ? -M_PI : M_PI;
}
inline void turn_at_apex(BudgetedState& x) { turn_at_apex(x.state); }

// What an observer sees of a state: a state just past the apex, which the flight loop turns as
// soon as the integrator hands it back, already turned, so no row shows a negative speed.
template <class X>
X shown_turned(const X& x) {
  if (!(flight_state(x).speed_m_s < 0.0)) return x;
  X turned = x;
  turn_at_apex(turned);
  return turned;
}

}  // namespace ascent
