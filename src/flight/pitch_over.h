// The gravity-turn start (launch.pitch_over): a vertical rise, then the flight-path angle set once.
//
// The vertical rise needs nothing special: from launch (psi = pi/2, the launch branch at v = 0)
// Eq. (17) keeps psi at pi/2 exactly while alpha = 0, because cos(psi) is evaluated as
// sin(pi/2 - psi) = 0 (physics/equations_of_motion.cpp). So "still in the vertical rise" is a
// property of the state itself, psi == pi/2 bit for bit, and a flight re-started from a stored
// state (the solver's STORE) knows whether the pitch-over is still to come without a flag: the
// kick makes psi < pi/2 (the loader requires 0 < angle < pi/2). A tilt window that opens before
// the pitch-over also ends the vertical rise, and the pitch-over then never happens (the loader
// rejects a time-triggered pitch-over after such a window; for an altitude trigger it is the
// mission's choice).
#pragma once

#include <cmath>
#include <optional>

#include "physics/loss_budget.h"
#include "physics/state.h"
#include "settings/mission_settings.h"

namespace ascent {

inline bool in_vertical_rise(const State& s) { return s.flight_path_angle_rad == launch_state().flight_path_angle_rad; }

// Whether the pitch-over is still to come at this state.
inline bool pitch_over_pending(const std::optional<PitchOverSettings>& pitch_over, const State& s) {
  return pitch_over.has_value() && in_vertical_rise(s);
}

// Whether a pending pitch-over is due at (time from launch, state): its time reached, or its
// altitude.
inline bool pitch_over_due(const PitchOverSettings& pitch_over, double time_s, const State& s) {
  if (pitch_over.time_s) return time_s >= *pitch_over.time_s;
  return s.altitude_m >= *pitch_over.altitude_m;
}

// The kick itself: psi set to the given angle, nothing else touched.
inline void pitch_over(State& s, const PitchOverSettings& p) { s.flight_path_angle_rad = p.flight_path_angle_rad; }
inline void pitch_over(BudgetedState& x, const PitchOverSettings& p) { pitch_over(x.state, p); }

// Applies the pitch-over if it is pending and due; true if it did.
template <class X>
bool pitch_over_if_due(const std::optional<PitchOverSettings>& p, double time_s, X& x) {
  if (!pitch_over_pending(p, flight_state(x)) || !pitch_over_due(*p, time_s, flight_state(x))) return false;
  pitch_over(x, *p);
  return true;
}

}  // namespace ascent
