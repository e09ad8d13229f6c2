#include "analysis/injection.h"

#include <cmath>
#include <limits>

#include "analysis/earth_rotation.h"
#include "analysis/orbit_elements.h"

namespace ascent {

Injection injection_at(const InjectionSite& site, const StateRecord& final, double launch_azimuth_rad) {
  const InertialInjection inertial =
      inertial_injection(final.speed_m_s, final.flight_path_angle_rad, launch_azimuth_rad, site.latitude_rad,
                         site.earth_radius_m, site.rotation_altitude_m, site.rotation_rate_rad_s);
  const OrbitElements orbit =
      orbit_from_state(site.gravitational_parameter_m3_s2, site.earth_radius_m + final.altitude_m, inertial.speed_m_s,
                       inertial.flight_path_angle_rad, site.earth_radius_m);
  Injection out;
  out.launch_azimuth_rad = launch_azimuth_rad;
  out.rotation_speed_m_s = inertial.rotation_speed_m_s;
  out.inertial_speed_m_s = inertial.speed_m_s;
  out.inertial_flight_path_angle_rad = inertial.flight_path_angle_rad;
  out.inertial_azimuth_rad = inertial.azimuth_rad;
  out.inclination_rad = inertial.inclination_rad;
  out.orbit = orbit.kind;
  out.semi_major_axis_m = orbit.semi_major_axis_m;
  out.eccentricity = orbit.eccentricity;
  out.perigee_altitude_m = orbit.perigee_radius_m - site.earth_radius_m;
  out.apogee_altitude_m = orbit.apogee_radius_m - site.earth_radius_m;  // NaN stays NaN (escape)
  // The contract: the period only of a closed orbit (a suborbital arc never completes one).
  out.period_s = orbit.kind == OrbitKind::closed ? orbit.period_s : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace ascent
