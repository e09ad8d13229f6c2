// The state of the 3-D flight (flight: rotating_earth): ECI position and velocity, and whether the
// vertical rise still holds. Mass is not a state, as in the planar model: it is the stage's known
// function of time.
//
// `vertical_rise` is 1 until the pitch-over (launch.pitch_over) ends the rise, then 0. It rides in
// the state, with a derivative of exactly 0, so a flight re-started from a stored state (the
// solver's STORE) knows whether its pitch-over is still to come, as the planar state knows it from
// psi == pi/2 bit for bit. Every integrator adds multiples of derivatives to it, which leaves it
// exactly as it was; the error norm (StateComponents) does not see it.
#pragma once

#include <cstddef>

#include "base/vec3.h"
#include "integrate/state_components.h"

namespace ascent {

struct EciState {
  Vec3 position_m;
  Vec3 velocity_m_s;  // inertial
  double vertical_rise = 1.0;

  bool rising() const { return vertical_rise > 0.5; }
};

inline EciState operator+(const EciState& a, const EciState& b) {
  return {a.position_m + b.position_m, a.velocity_m_s + b.velocity_m_s, a.vertical_rise + b.vertical_rise};
}
inline EciState operator*(double k, const EciState& a) {
  return {k * a.position_m, k * a.velocity_m_s, k * a.vertical_rise};
}
inline EciState operator/(const EciState& a, double k) {
  return {a.position_m / k, a.velocity_m_s / k, a.vertical_rise / k};
}

inline bool is_finite(const EciState& s) { return is_finite(s.position_m) && is_finite(s.velocity_m_s); }

// dopri5's view: position (m) and velocity (m/s), the rise flag left out.
template <>
struct StateComponents<EciState> {
  static constexpr std::size_t size = 6;
  static double get(const EciState& s, std::size_t i) {
    switch (i) {
      case 0: return s.position_m.x;
      case 1: return s.position_m.y;
      case 2: return s.position_m.z;
      case 3: return s.velocity_m_s.x;
      case 4: return s.velocity_m_s.y;
      default: return s.velocity_m_s.z;
    }
  }
};

}  // namespace ascent
