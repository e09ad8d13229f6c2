// environment.wind: a horizontal wind, a function of geometric altitude, in the local east/north
// frame at the vehicle's position (contract: "Dispersions and Monte Carlo statistics").
//
//   A row [h, s, a]: at altitude h a wind of speed s blowing FROM azimuth a (north through east,
//   the meteorological convention), so it moves the air TOWARD a + 180 deg:
//     w = -k s (sin a e + cos a n),   k = environment.wind_scale,
//   e, n the local east and north at r (physics/rotating_earth.h's local_frame). s and a are each
//   linear in altitude between rows (angles as written, no wrapping), the first row's values below
//   it, no wind above the last row. A wind FROM 270 deg (west) blows toward the east: w = +k s e.
#pragma once

#include <vector>

#include "base/vec3.h"
#include "settings/mission_settings.h"

namespace ascent {

// The table's speed (before wind_scale) and from-azimuth at an altitude; a speed of 0 above the
// last row.
struct WindAtAltitude {
  double speed_m_s = 0.0;
  double from_azimuth_rad = 0.0;
};

WindAtAltitude wind_at_altitude(const WindSettings& wind, double altitude_m);

// The wind's velocity in ECI at position r (radius |r|, altitude |r| - R): zero where the
// environment has no wind table.
Vec3 wind_velocity_m_s(const EnvironmentSettings& environment, const Vec3& r);

// dw/dt along the motion r' = v (v inertial), for the loss budget (physics/loss_budget.h): w
// changes with the altitude, h' = u . v, through the segment's slopes of speed and azimuth, and
// with the position, through the local frame, which turns as the vehicle moves over the sphere
// (L and lambda the latitude and the longitude in ECI, lambda' cos L = v . e / |r|,
// L' = v . n / |r|):
//   e' = (v . e / |r|) (tan L n - u),   n' = -(v . n / |r|) u - (v . e / |r|) tan L e.
// The slopes are those of the segment wind_at_altitude interpolates in (0 below the first row
// and above the last); a row's altitude is an edge the adaptive integrators end their steps on.
Vec3 wind_rate_m_s2(const EnvironmentSettings& environment, const Vec3& r, const Vec3& v);

// Whether any wind blows: a table with a speed not 0, and a wind_scale not 0.
bool flies_wind(const EnvironmentSettings& environment);

// The altitudes of the table's rows, ascending: the wind has a kink at each (its slope jumps) and
// jumps to none above the last, so an integrator meant to converge ends its steps there. None
// without a wind.
std::vector<double> wind_edges_m(const EnvironmentSettings& environment);

}  // namespace ascent
