#include "physics/wind.h"

#include <cmath>

#include "physics/rotating_earth.h"

namespace ascent {

WindAtAltitude wind_at_altitude(const WindSettings& wind, double altitude_m) {
  const std::vector<WindRow>& rows = wind.rows;
  if (rows.empty() || altitude_m > rows.back().altitude_m) return {};  // none above the last row
  if (!(altitude_m > rows.front().altitude_m)) return {rows.front().speed_m_s, rows.front().from_azimuth_rad};
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (altitude_m <= rows[i].altitude_m) {
      const WindRow& a = rows[i - 1];
      const WindRow& b = rows[i];
      const double f = (altitude_m - a.altitude_m) / (b.altitude_m - a.altitude_m);
      return {a.speed_m_s + (b.speed_m_s - a.speed_m_s) * f,
              a.from_azimuth_rad + (b.from_azimuth_rad - a.from_azimuth_rad) * f};
    }
  }
  return {rows.back().speed_m_s, rows.back().from_azimuth_rad};
}

Vec3 wind_velocity_m_s(const EnvironmentSettings& environment, const Vec3& r) {
  if (!environment.wind) return {};
  const WindAtAltitude at = wind_at_altitude(*environment.wind, norm(r) - environment.earth_radius_m);
  const double speed = environment.wind_scale * at.speed_m_s;
  // No wind (+0 exactly): v - omega x r - 0 is v - omega x r bit for bit, as with no table.
  if (speed == 0.0) return {};
  const LocalFrame local = local_frame(r);
  // Blowing from a: toward a + pi, i.e. -(sin a e + cos a n).
  return (-speed) * (std::sin(at.from_azimuth_rad) * local.east + std::cos(at.from_azimuth_rad) * local.north);
}

namespace {

// The slopes d(speed)/dh and d(azimuth)/dh of the segment containing h, as wind_at_altitude picks it.
struct WindSlopes {
  double speed_per_m = 0.0;
  double azimuth_per_m = 0.0;
};

WindSlopes wind_slopes(const WindSettings& wind, double altitude_m) {
  const std::vector<WindRow>& rows = wind.rows;
  if (rows.empty() || altitude_m > rows.back().altitude_m || !(altitude_m > rows.front().altitude_m)) return {};
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (altitude_m <= rows[i].altitude_m) {
      const double dh = rows[i].altitude_m - rows[i - 1].altitude_m;
      return {(rows[i].speed_m_s - rows[i - 1].speed_m_s) / dh,
              (rows[i].from_azimuth_rad - rows[i - 1].from_azimuth_rad) / dh};
    }
  }
  return {};
}

}  // namespace

Vec3 wind_rate_m_s2(const EnvironmentSettings& environment, const Vec3& r, const Vec3& v) {
  if (!environment.wind) return {};
  const double radius = norm(r);
  const double altitude_m = radius - environment.earth_radius_m;
  const WindAtAltitude at = wind_at_altitude(*environment.wind, altitude_m);
  const WindSlopes slope = wind_slopes(*environment.wind, altitude_m);
  const LocalFrame local = local_frame(r);
  const double climb = dot(local.up, v);  // h'
  const double east_rate = dot(v, local.east) / radius;
  const double north_rate = dot(v, local.north) / radius;
  const double tan_latitude = local.up.z / std::hypot(local.up.x, local.up.y);
  const Vec3 east_dot = east_rate * (tan_latitude * local.north - local.up);
  const Vec3 north_dot = (-north_rate) * local.up - (east_rate * tan_latitude) * local.east;
  const double sin_a = std::sin(at.from_azimuth_rad);
  const double cos_a = std::cos(at.from_azimuth_rad);
  const Vec3 along = sin_a * local.east + cos_a * local.north;    // w = -k s along
  const Vec3 turned = cos_a * local.east - sin_a * local.north;   // d(along)/da
  const Vec3 rate = (slope.speed_per_m * climb) * along + (at.speed_m_s * slope.azimuth_per_m * climb) * turned +
                    at.speed_m_s * (sin_a * east_dot + cos_a * north_dot);
  return (-environment.wind_scale) * rate;
}

bool flies_wind(const EnvironmentSettings& environment) {
  if (!environment.wind || environment.wind_scale == 0.0) return false;
  for (const WindRow& row : environment.wind->rows) {
    if (row.speed_m_s != 0.0) return true;
  }
  return false;
}

std::vector<double> wind_edges_m(const EnvironmentSettings& environment) {
  std::vector<double> edges;
  // A table of calm, or one scaled to nothing, is no wind: no edges, so the flight's steps are
  // those of a mission without it, bit for bit.
  if (flies_wind(environment)) {
    for (const WindRow& row : environment.wind->rows) edges.push_back(row.altitude_m);
  }
  return edges;
}

}  // namespace ascent
