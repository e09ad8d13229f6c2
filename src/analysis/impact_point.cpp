#include "analysis/impact_point.h"

#include <cmath>
#include <limits>

namespace ascent {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// The eccentric anomaly's mean anomaly at true anomaly nu, for an ellipse of eccentricity e.
double mean_anomaly(double nu, double e) {
  const double E = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(nu / 2.0), std::sqrt(1.0 + e) * std::cos(nu / 2.0));
  return E - e * std::sin(E);
}

}  // namespace

ImpactPoint impact_point(double mu_m3_s2, double surface_radius_m, double rotation_rate_rad_s, double time_s,
                         const Vec3& r, const Vec3& v) {
  const ImpactPoint none{kNone, kNone, kNone};
  const Vec3 h = cross(r, v);
  const double h2 = dot(h, h);
  const double radius = norm(r);
  if (!(h2 > 0.0)) return none;
  const Vec3 e_vec = cross(v, h) / mu_m3_s2 - r / radius;
  const double e = norm(e_vec);
  const double p = h2 / mu_m3_s2;
  if (!(e > 0.0) || !(e < 1.0)) return none;
  // r = p / (1 + e cos nu) = R on the way down: nu in (pi, 2 pi).
  const double cos_nu = (p / surface_radius_m - 1.0) / e;
  if (!(cos_nu >= -1.0 && cos_nu <= 1.0)) return none;
  const double nu_impact = 2.0 * M_PI - std::acos(cos_nu);
  const Vec3 P = e_vec / e;
  const Vec3 Q = cross(h / std::sqrt(h2), P);
  const double nu_now = std::atan2(dot(r, Q), dot(r, P));
  const double a = p / (1.0 - e * e);
  const double n = std::sqrt(mu_m3_s2 / (a * a * a));
  double dM = mean_anomaly(nu_impact, e) - mean_anomaly(nu_now, e);
  // Forward in time to the next descending crossing: at most one period ahead; a state already
  // below the surface (or on it, falling) is at its impact now.
  dM = std::fmod(dM, 2.0 * M_PI);
  if (dM < 0.0) dM += 2.0 * M_PI;
  const bool down = radius <= surface_radius_m && dot(r, v) <= 0.0;
  if (down) dM = 0.0;
  const double time_of_flight_s = dM / n;
  const Vec3 where = down ? (surface_radius_m / radius) * r
                          : surface_radius_m * (std::cos(nu_impact) * P + std::sin(nu_impact) * Q);
  const double turned = rotation_rate_rad_s * (time_s + time_of_flight_s);
  const double x = std::cos(turned) * where.x + std::sin(turned) * where.y;
  const double y = -std::sin(turned) * where.x + std::cos(turned) * where.y;
  return {std::atan2(where.z, std::hypot(x, y)), std::atan2(y, x), time_of_flight_s};
}

}  // namespace ascent
