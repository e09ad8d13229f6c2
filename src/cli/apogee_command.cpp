#include "cli/apogee_command.h"

#include <cstdio>

#include <CLI/CLI.hpp>

#include "base/input_error.h"
#include "cli/exit_status.h"
#include "cli/quantity_option.h"
#include "output/apogee_table.h"
#include "settings/mission_settings.h"
#include "sweep/vary_spec.h"

namespace ascent {

namespace {

// The speeds of SPEC, SI. The sweep's parser names its errors "--vary: PATH"; here they are the
// option's.
std::vector<double> speeds_m_s(const std::string& spec) {
  sweep::SettingsPath path;
  path.text = "--speed";
  path.kind = units::Kind::speed;
  try {
    const sweep::VarySpec parsed = sweep::parse_list_or_range(path, spec);
    std::vector<double> speeds;
    for (std::uint64_t i = 0; i < parsed.point_count(); ++i) speeds.push_back(parsed.point(i));
    return speeds;
  } catch (const InputError& error) {
    throw InputError(error.kind(), "--speed", 0, 0, "", error.found(), error.expected());
  }
}

}  // namespace

CLI::App* add_apogee_command(CLI::App& app, ApogeeOptions& options) {
  CLI::App* command = app.add_subcommand(
      "apogee", "Print the report's Fig. 3 as CSV: the apogee altitude of the orbit entered horizontally at each "
                "perigee speed (perigee_speed_km_s, apogee_altitude_km, apogee_altitude_nmi)");
  command->add_option("--perigee-altitude", options.perigee_altitude, "The perigee altitude: '185.2 km', '100 nmi', bare in m")
      ->required();
  command
      ->add_option("--speed", options.speeds,
                   "Perigee speeds: a list a,b,c or a range start:stop:step, e.g. 7.8km/s:8.6km/s:0.01km/s (bare in "
                   "m/s); below circular or at escape the apogee fields are empty")
      ->required();
  command->add_option("--gravitational-parameter", options.gravitational_parameter,
                      "K, default the report's 3.986012e14 m^3/s^2");
  command->add_option("--earth-radius", options.earth_radius, "R, default the report's 6378.145 km");
  return command;
}

int run_apogee(const ApogeeOptions& options) {
  const EnvironmentSettings report;  // the defaults are the report's K and R
  const double mu = options.gravitational_parameter.empty()
                        ? report.gravitational_parameter_m3_s2
                        : quantity_option(options.gravitational_parameter, units::Kind::gravitational_parameter,
                                          "--gravitational-parameter");
  const double radius = options.earth_radius.empty()
                            ? report.earth_radius_m
                            : quantity_option(options.earth_radius, units::Kind::length, "--earth-radius");
  const double altitude = quantity_option(options.perigee_altitude, units::Kind::length, "--perigee-altitude");
  if (!(mu > 0.0)) throw InputError(InputError::Kind::semantic, "--gravitational-parameter", 0, 0, "",
                                    options.gravitational_parameter, "a gravitational parameter greater than 0");
  if (!(radius > 0.0)) throw InputError(InputError::Kind::semantic, "--earth-radius", 0, 0, "", options.earth_radius,
                                        "a length greater than 0");
  if (!(radius + altitude > 0.0)) {
    throw InputError(InputError::Kind::semantic, "--perigee-altitude", 0, 0, "", options.perigee_altitude,
                     "a perigee above the Earth's centre");
  }
  const std::string out = apogee_table_csv(mu, radius, altitude, speeds_m_s(options.speeds));
  std::fwrite(out.data(), 1, out.size(), stdout);
  return exit_ok;
}

}  // namespace ascent
