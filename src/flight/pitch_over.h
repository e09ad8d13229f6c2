// The gravity-turn start (launch.pitch_over): a vertical rise, then the flight-path angle set once.
//
// The vertical rise needs nothing special: from launch (psi = pi/2, the launch branch at v = 0)
// Eq. (17) keeps psi at pi/2 exactly while alpha = 0, because cos(psi) is evaluated as
// sin(pi/2 - psi) = 0 (physics/equations_of_motion.cpp). So "still in the vertical rise" is a
// property of the state itself, psi == pi/2 bit for bit, and a flight re-started from a stored
// state (the solver's STORE) knows whether the pitch-over is still to come without a flag: the
// kick makes psi < pi/2 (the loader requires 0 < angle < pi/2). A tilt window that opens before
// the pitch-over also ends the vertical rise, and the pitch-over then never happens: the loader
// rejects a time-triggered pitch-over after such a window, and an altitude-triggered one beside
// any tilt window or attitude table (issue 23: it was silently dropped when the window came first).
#pragma once

#include <cmath>
#include <optional>

#include <type_traits>

#include "flight/flight_model.h"
#include "flight/flight_plan.h"
#include "physics/state.h"
#include "settings/mission_settings.h"

namespace ascent {

inline bool in_vertical_rise(const State& s) { return s.flight_path_angle_rad == launch_state().flight_path_angle_rad; }

// In the 3-D model the rise is the state's flag (physics/eci_state.h), which the kick clears.
template <class X>
bool in_vertical_rise(const FlightPlan& plan, const X& x) {
  if (const EciState* s = eci(x)) return s->rising();
  return in_vertical_rise(flight_view(plan, x));
}

// Whether the pitch-over is still to come at this state.
template <class X>
bool pitch_over_pending(const FlightPlan& plan, const X& x) {
  return plan.pitch_over.has_value() && in_vertical_rise(plan, x);
}

// Whether a pending pitch-over is due at (time from launch, state): its time reached, or its
// altitude.
inline bool pitch_over_due(const PitchOverSettings& pitch_over, double time_s, const State& s) {
  if (pitch_over.time_s) return time_s >= *pitch_over.time_s;
  return s.altitude_m >= *pitch_over.altitude_m;
}

// The kick itself: psi set to the given angle, nothing else touched; in 3-D, v_rel turned within
// the launch plane (physics/rotating_earth.h).
template <class X>
void pitch_over(const FlightPlan& plan, X& x) {
  if constexpr (std::is_same_v<X, State>) {
    x.flight_path_angle_rad = plan.pitch_over->flight_path_angle_rad;
  } else if constexpr (std::is_same_v<X, BudgetedState>) {
    x.state.flight_path_angle_rad = plan.pitch_over->flight_path_angle_rad;
  } else {
    eci_pitch_over(plan.environment, plan.frame, plan.pitch_over->flight_path_angle_rad, *eci(x));
  }
}

// Applies the pitch-over if it is pending and due; true if it did.
template <class X>
bool pitch_over_if_due(const FlightPlan& plan, double time_s, X& x) {
  if (!pitch_over_pending(plan, x) || !pitch_over_due(*plan.pitch_over, time_s, flight_view(plan, x))) return false;
  pitch_over(plan, x);
  return true;
}

}  // namespace ascent
