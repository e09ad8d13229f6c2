#include "analysis/orbit_elements.h"

#include <cmath>
#include <limits>

namespace ascent {

OrbitElements orbit_from_state(double mu_m3_s2, double radius_m, double speed_m_s, double flight_path_angle_rad,
                               double surface_radius_m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  OrbitElements orbit;
  const double energy = speed_m_s * speed_m_s / 2.0 - mu_m3_s2 / radius_m;  // specific, vis-viva
  const double h = radius_m * speed_m_s * std::cos(flight_path_angle_rad);  // specific angular momentum
  const double p = h * h / mu_m3_s2;                                        // semi-latus rectum
  orbit.eccentricity = std::sqrt(std::max(0.0, 1.0 + 2.0 * energy * h * h / (mu_m3_s2 * mu_m3_s2)));
  orbit.perigee_radius_m = p / (1.0 + orbit.eccentricity);
  if (energy >= 0.0) {
    orbit.kind = OrbitKind::escape;
    orbit.semi_major_axis_m = energy == 0.0 ? std::numeric_limits<double>::infinity() : -mu_m3_s2 / (2.0 * energy);
    orbit.apogee_radius_m = nan;
    orbit.period_s = nan;
    return orbit;
  }
  orbit.semi_major_axis_m = -mu_m3_s2 / (2.0 * energy);
  // r_a + r_p = 2a, not p / (1 - e): a radial state (h = 0) has p = 0 and e = 1, so the latter is
  // 0/0 there, and it loses digits to the cancellation in 1 - e on any nearly radial one.
  orbit.apogee_radius_m = 2.0 * orbit.semi_major_axis_m - orbit.perigee_radius_m;
  orbit.period_s = 2.0 * M_PI * std::sqrt(std::pow(orbit.semi_major_axis_m, 3) / mu_m3_s2);
  orbit.kind = orbit.perigee_radius_m < surface_radius_m ? OrbitKind::suborbital : OrbitKind::closed;
  return orbit;
}

double apogee_radius_from_perigee_speed(double mu_m3_s2, double perigee_radius_m, double perigee_speed_m_s) {
  const double circular = std::sqrt(mu_m3_s2 / perigee_radius_m);
  if (perigee_speed_m_s < circular || perigee_speed_m_s >= std::sqrt(2.0) * circular)
    return std::numeric_limits<double>::quiet_NaN();
  // Energy and angular momentum at the perigee: r_a = r_p / (2 mu / (r_p v^2) - 1).
  return perigee_radius_m / (2.0 * mu_m3_s2 / (perigee_radius_m * perigee_speed_m_s * perigee_speed_m_s) - 1.0);
}

}  // namespace ascent
