// The two-body orbit through a state: what an injection state means once the vehicle coasts.
#pragma once

#include "base/orbit_kind.h"

namespace ascent {

struct OrbitElements {
  OrbitKind kind = OrbitKind::closed;
  double semi_major_axis_m = 0.0;  // negative for an escape (hyperbolic) orbit; inf for parabolic
  double eccentricity = 0.0;
  double perigee_radius_m = 0.0;
  double apogee_radius_m = 0.0;    // NaN unless closed or suborbital
  double period_s = 0.0;           // NaN unless the ellipse is closed or suborbital
};

// Vis-viva and the angular momentum from radius, speed and flight-path angle (from the local
// horizontal), for gravitational parameter mu. `surface_radius_m` decides "suborbital": a perigee
// below the surface. Valid for any flight-path angle.
OrbitElements orbit_from_state(double mu_m3_s2, double radius_m, double speed_m_s, double flight_path_angle_rad,
                               double surface_radius_m);

// Fig. 3 of the report: the apogee radius of the orbit whose perigee, at `perigee_radius_m`, is
// passed horizontally at `perigee_speed_m_s`. NaN when that speed is below circular (the point is
// then the apogee) or at/above escape.
double apogee_radius_from_perigee_speed(double mu_m3_s2, double perigee_radius_m, double perigee_speed_m_s);

}  // namespace ascent
