#include "output/apogee_table.h"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "analysis/orbit_elements.h"
#include "output/csv_number.h"

namespace ascent {
namespace {

constexpr double kNauticalMile_m = 1852.0;

}  // namespace

std::string apogee_table_csv(double gravitational_parameter_m3_s2, double earth_radius_m, double perigee_altitude_m,
                             const std::vector<double>& perigee_speeds_m_s) {
  std::string out = "perigee_speed_km_s,apogee_altitude_km,apogee_altitude_nmi\n";
  const double perigee_radius_m = earth_radius_m + perigee_altitude_m;
  for (double speed : perigee_speeds_m_s) {
    const double apogee_altitude_m =
        apogee_radius_from_perigee_speed(gravitational_parameter_m3_s2, perigee_radius_m, speed) - earth_radius_m;
    fmt::format_to(std::back_inserter(out), "{}", speed / 1000.0);
    append_csv_number(out, apogee_altitude_m / 1000.0);
    append_csv_number(out, apogee_altitude_m / kNauticalMile_m);
    out += '\n';
  }
  return out;
}

}  // namespace ascent
