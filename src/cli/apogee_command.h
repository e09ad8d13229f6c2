// `ascent apogee --perigee-altitude H --speed SPEC`: the report's Fig. 3 (apogee altitude
// against perigee injection speed at a given perigee altitude) as CSV on stdout,
// perigee_speed_km_s,apogee_altitude_km,apogee_altitude_nmi (output/apogee_table.h). SPEC is a
// sweep's list a,b,c or range start:stop:step (sweep/vary_spec.h), values "<number><unit>" of
// speed or bare in m/s; H a length, bare in m. The Earth is the report's unless
// --gravitational-parameter and --earth-radius say otherwise.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace ascent {

struct ApogeeOptions {
  std::string perigee_altitude;
  std::string speeds;
  std::string gravitational_parameter;  // empty: the report's K
  std::string earth_radius;             // empty: the report's R
};

CLI::App* add_apogee_command(CLI::App& app, ApogeeOptions& options);

// Throws InputError (exit 2) for a bad option; nothing is printed then.
int run_apogee(const ApogeeOptions& options);

}  // namespace ascent
