#include "cli/atmosphere_command.h"

#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/exit_status.h"
#include "cli/quantity_option.h"
#include "loader/load_mission.h"
#include "physics/atmosphere.h"
#include "units/quantity.h"

namespace ascent {

namespace {

// A length: "<number> <unit>" of length, or a bare number in m.
double altitude_m(const std::string& text) { return quantity_option(text, units::Kind::length, "ALTITUDE"); }

// Shortest round-trip, C locale; undefined values (NaN: no air) are empty.
std::string cell(double value) { return std::isfinite(value) ? fmt::format("{}", value) : std::string(); }

}  // namespace

CLI::App* add_atmosphere_command(CLI::App& app, AtmosphereOptions& options) {
  CLI::App* command = app.add_subcommand(
      "atmosphere", "Print an atmosphere model's profile as CSV (altitude_km, temperature_k, pressure_pa, "
                    "density_kg_m3, speed_of_sound_m_s)");
  command
      ->add_option("MODEL", options.model,
                   "rally6, vacuum, us1976, or an inline YAML mapping: '{model: exponential, density: 1.225, "
                   "scale_height: 7.5 km}', '{model: table, file: atmo.csv}' (relative to the working directory)")
      ->required();
  command->add_option("ALTITUDE", options.altitudes, "Altitudes: '10 km', '30000 ft', or a bare number in m")
      ->required();
  return command;
}

int run_atmosphere(const AtmosphereOptions& options) {
  const EnvironmentSettings environment = load_atmosphere_text(options.model, "MODEL");
  std::vector<double> altitudes;
  for (const std::string& text : options.altitudes) altitudes.push_back(altitude_m(text));
  std::string out = "altitude_km,temperature_k,pressure_pa,density_kg_m3,speed_of_sound_m_s\n";
  for (double h : altitudes) {
    const AtmosphereProfile p = atmosphere_profile(environment, h);
    out += fmt::format("{},{},{},{},{}\n", h / 1000.0, cell(p.temperature_k), cell(p.pressure_pa),
                       cell(p.density_kg_m3), cell(p.speed_of_sound_m_s));
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return exit_ok;
}

}  // namespace ascent
