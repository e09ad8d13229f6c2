#include "analysis/inertial_orbit.h"

#include <cmath>
#include <limits>

#include "analysis/orbit_elements.h"

namespace ascent {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// atan2's (-pi, pi] onto [0, 2 pi). A tiny negative angle (-1e-17 from rounding at a node or
// perigee) would become 2 pi - 1e-17, which rounds to 2 pi itself: that is 0 on the circle.
double wrap_two_pi(double angle_rad) {
  if (angle_rad >= 0.0) return angle_rad;
  const double wrapped = angle_rad + kTwoPi;
  return wrapped >= kTwoPi ? 0.0 : wrapped;
}

// The angle from unit vector `from` to `to` about the axis `axis` (unit, normal to both),
// positive counter-clockwise seen from its tip: atan2 keeps full accuracy near 0 and pi, where
// acos of the dot product loses half the digits.
double angle_about(const Vec3& from, const Vec3& to, const Vec3& axis) {
  return wrap_two_pi(std::atan2(dot(cross(from, to), axis), dot(from, to)));
}

}  // namespace

Injection injection_from_eci(double mu_m3_s2, double earth_radius_m, const Vec3& r, const Vec3& v) {
  const double radius_m = norm(r);
  const Vec3 u = r / radius_m;
  const double speed_m_s = norm(v);
  const double flight_path_angle_rad = std::atan2(dot(u, v), norm(cross(u, v)));

  Injection out;
  out.flown = true;
  out.launch_azimuth_rad = 0.0;
  out.rotation_speed_m_s = kNaN;
  out.inertial_speed_m_s = speed_m_s;
  out.inertial_flight_path_angle_rad = flight_path_angle_rad;

  const Vec3 z{0.0, 0.0, 1.0};
  const Vec3 east = unit(cross(z, u));
  const Vec3 north = cross(u, east);
  const double v_east = dot(v, east);
  const double v_north = dot(v, north);
  // On the axis there is no east; with no horizontal velocity there is no direction of it.
  out.inertial_azimuth_rad =
      (norm(east) > 0.0 && (v_east != 0.0 || v_north != 0.0)) ? wrap_two_pi(std::atan2(v_east, v_north)) : kNaN;

  const OrbitElements orbit = orbit_from_state(mu_m3_s2, radius_m, speed_m_s, flight_path_angle_rad, earth_radius_m);
  out.orbit = orbit.kind;
  out.semi_major_axis_m = orbit.semi_major_axis_m;
  out.perigee_altitude_m = orbit.perigee_radius_m - earth_radius_m;
  out.apogee_altitude_m = orbit.apogee_radius_m - earth_radius_m;  // NaN stays NaN (escape)
  // As the planar injection: a period only for a closed orbit (a suborbital arc never completes one).
  out.period_s = orbit.kind == OrbitKind::closed ? orbit.period_s : kNaN;

  // The eccentricity vector, (v x h)/mu - u, points at the perigee. Its length is the
  // eccentricity, and is taken as such rather than orbit_from_state's sqrt(1 + 2 E h^2 / mu^2):
  // there a circular orbit's 1 - 1 leaves a rounding of ~1e-16 under the root, so e ~ 1e-8 of
  // noise, above the 1e-9 below which the perigee is said not to exist; here the same rounding
  // gives e ~ 1e-16. Elsewhere the two agree to rounding.
  const Vec3 h = cross(r, v);
  const double h_norm = norm(h);
  const Vec3 e_vec = cross(v, h) / mu_m3_s2 - u;
  const double eccentricity = norm(e_vec);
  out.eccentricity = eccentricity;
  // Radial (h at rounding level): no orbit plane, so no inclination, node or angle within it.
  if (!(h_norm >= kPlaneMinSinRadial * radius_m * speed_m_s)) {
    out.inclination_rad = kNaN;
    return out;  // raan, argument of perigee and true anomaly stay NaN
  }
  const Vec3 h_hat = h / h_norm;
  const double h_xy = std::hypot(h.x, h.y);
  out.inclination_rad = std::atan2(h_xy, h.z);  // cos i = h_z/|h|, accurate at 0 and pi too
  const bool has_node = h_xy / h_norm >= kNodeLineMinSinInclination;
  const bool has_perigee = eccentricity >= kPerigeeMinEccentricity;
  const Vec3 node = unit(Vec3{-h.y, h.x, 0.0});  // z x h: toward the ascending node
  const Vec3 perigee = unit(e_vec);
  if (has_node) out.raan_rad = wrap_two_pi(std::atan2(node.y, node.x));
  if (has_node && has_perigee) out.argument_of_perigee_rad = angle_about(node, perigee, h_hat);
  // An equatorial orbit has no node but still a perigee, and the true anomaly is measured from it.
  if (has_perigee) out.true_anomaly_rad = angle_about(perigee, u, h_hat);
  return out;
}

}  // namespace ascent
