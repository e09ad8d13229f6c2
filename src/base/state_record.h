// A point of a flight as the results record it. The solve fills it, the analyses (injection)
// read it, the outputs print it: a plain record every one of those layers can name.
#pragma once

namespace ascent {

// The state at a point of the flight, SI.
struct StateRecord {
  double time_s = 0.0;
  double speed_m_s = 0.0;
  double flight_path_angle_rad = 0.0;
  double altitude_m = 0.0;
  double range_m = 0.0;
  double mass_kg = 0.0;
};

}  // namespace ascent
