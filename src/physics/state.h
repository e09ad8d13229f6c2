// The state of planar flight integrated by Eq. (16), (17), (19), (20), and its arithmetic for
// the integrators. Mass is not a state: it is the stage's known function of time (subroutine MASS).
#pragma once

#include <cmath>
#include <cstddef>

#include "integrate/state_components.h"

namespace ascent {

struct State {
  double speed_m_s = 0.0;              // v
  double flight_path_angle_rad = 0.0;  // psi, from the local horizontal
  double altitude_m = 0.0;             // y
  double range_m = 0.0;                // x, ground range
};

inline State operator+(const State& a, const State& b) {
  return {a.speed_m_s + b.speed_m_s, a.flight_path_angle_rad + b.flight_path_angle_rad,
          a.altitude_m + b.altitude_m, a.range_m + b.range_m};
}

inline State operator*(double k, const State& a) {
  return {k * a.speed_m_s, k * a.flight_path_angle_rad, k * a.altitude_m, k * a.range_m};
}

// Division, not multiplication by 1/k: the listing's RK4 writes VK1/2. and (...)/6.
inline State operator/(const State& a, double k) {
  return {a.speed_m_s / k, a.flight_path_angle_rad / k, a.altitude_m / k, a.range_m / k};
}

inline bool is_finite(const State& s) {
  return std::isfinite(s.speed_m_s) && std::isfinite(s.flight_path_angle_rad) && std::isfinite(s.altitude_m) &&
         std::isfinite(s.range_m);
}

// Launch: t = 0, v = 0, psi = pi/2, altitude and range 0.
inline State launch_state() { return {0.0, M_PI / 2.0, 0.0, 0.0}; }

// dopri5's view of the state (integrate/state_components.h): every component, each in its SI unit.
template <>
struct StateComponents<State> {
  static constexpr std::size_t size = 4;
  static double get(const State& s, std::size_t i) {
    switch (i) {
      case 0: return s.speed_m_s;
      case 1: return s.flight_path_angle_rad;
      case 2: return s.altitude_m;
      default: return s.range_m;
    }
  }
};

}  // namespace ascent
