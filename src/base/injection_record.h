// The injection as the results record it. analysis/injection.h computes it, the solve stores it
// in its summary, the outputs and the checks read it: a plain record below all of them.
#pragma once

#include <limits>

#include "base/orbit_kind.h"

namespace ascent {

// The final state as an inertial observer sees it (Eq. 25-26, generalised to any flight-path
// angle) and the two-body orbit it enters, for one launch azimuth (analysis/injection.h). A
// post-hoc correction, like the report's: an approximation, which `ascent rotation-study` measures
// (for Problem 1 the flown inertial speed is 1.5 % lower due east, up to 19 % at other azimuths).
struct Injection {
  double launch_azimuth_rad = 0.0;              // a0, from north through east
  double rotation_speed_m_s = 0.0;              // v0 = omega_E (R + y1) cos L0
  double inertial_speed_m_s = 0.0;
  double inertial_flight_path_angle_rad = 0.0;
  double inertial_azimuth_rad = 0.0;            // 0 to 2 pi, from north through east
  double inclination_rad = 0.0;                 // cos i = sin a cos L0 (Eq. 26)
  OrbitKind orbit = OrbitKind::closed;
  double semi_major_axis_m = 0.0;               // negative for an escape orbit
  double eccentricity = 0.0;
  double perigee_altitude_m = 0.0;              // below 0 for a suborbital one
  double apogee_altitude_m = 0.0;               // NaN for an escape orbit
  double period_s = 0.0;                        // NaN unless closed
  // From the flown inertial state (flight: rotating_earth) only; NaN in the post-hoc correction,
  // which has no node or perigee direction, and NaN where undefined: raan and the argument of
  // perigee when sin i < 1e-9, the argument of perigee and the true anomaly when e < 1e-9.
  double raan_rad = std::numeric_limits<double>::quiet_NaN();  // 0 to 2 pi
  double argument_of_perigee_rad = std::numeric_limits<double>::quiet_NaN();
  double true_anomaly_rad = std::numeric_limits<double>::quiet_NaN();
  bool flown = false;  // true: the flown 3-D inertial state; false: Eq. (25)-(26) after the fact
};

}  // namespace ascent
