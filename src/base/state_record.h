// A point of a flight as the results record it. The solve fills it, the analyses (injection)
// read it, the outputs print it: a plain record every one of those layers can name.
#pragma once

#include <limits>

#include "base/vec3.h"

namespace ascent {

// The state at a point of the flight, SI. The first six are both models'; in the 3-D model
// (flight: rotating_earth) speed and flight-path angle are air-relative and range is the
// great-circle distance from the pad. The rest exist in the 3-D model only and are NaN in the
// planar one.
struct StateRecord {
  static constexpr double none = std::numeric_limits<double>::quiet_NaN();

  double time_s = 0.0;
  double speed_m_s = 0.0;
  double flight_path_angle_rad = 0.0;
  double altitude_m = 0.0;
  double range_m = 0.0;
  double mass_kg = 0.0;

  double latitude_rad = none;    // geocentric
  double longitude_rad = none;   // Earth-fixed, -pi to pi
  double heading_rad = none;     // of v_rel's horizontal part, 0 to 2 pi from north; NaN when vertical
  double crossrange_m = none;    // signed distance from the launch plane, positive along its normal
  double inertial_speed_m_s = none;
  double inertial_flight_path_angle_rad = none;
  Vec3 position_m{none, none, none};    // ECI
  Vec3 velocity_m_s{none, none, none};  // ECI, inertial
};

}  // namespace ascent
