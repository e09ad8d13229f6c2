// The report's Fig. 3 as numbers: the apogee altitude of the orbit whose perigee, at a given
// altitude, is passed horizontally at each speed (analysis/orbit_elements.h,
// apogee_radius_from_perigee_speed). CSV, header first:
//   perigee_speed_km_s,apogee_altitude_km,apogee_altitude_nmi
// A speed below circular (the point would be the apogee) or at or above escape has no such
// apogee: its altitude fields are empty. Numbers shortest round-trip, C locale.
#pragma once

#include <string>
#include <vector>

namespace ascent {

std::string apogee_table_csv(double gravitational_parameter_m3_s2, double earth_radius_m, double perigee_altitude_m,
                             const std::vector<double>& perigee_speeds_m_s);

}  // namespace ascent
