// The instantaneous impact point (IIP) that range safety watches: where the vehicle would come
// down if its thrust stopped now, the two-body (Kepler) arc from the current inertial state
// meeting the sphere of the Earth's radius on its way down, in Earth-fixed latitude and longitude
// at the moment of impact. No drag, no J2: the range-safety convention, and what makes it a
// function of the state alone.
#pragma once

#include "base/vec3.h"

namespace ascent {

struct ImpactPoint {
  double latitude_rad;   // geocentric; NaN when the arc does not come down
  double longitude_rad;  // Earth-fixed, -pi to pi
  double time_of_flight_s;
};

// r, v in ECI at `time_s` from launch (the Earth-fixed frame is ECI at t = 0 and turns at
// `rotation_rate_rad_s`). NaN everywhere when the arc stays above `surface_radius_m` (perigee
// above it, or an escape orbit: only ellipses are followed) or the state is radial.
ImpactPoint impact_point(double mu_m3_s2, double surface_radius_m, double rotation_rate_rad_s, double time_s,
                         const Vec3& r, const Vec3& v);

}  // namespace ascent
