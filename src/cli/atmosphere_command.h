// `ascent atmosphere MODEL ALTITUDE...`: a model's profile as CSV on stdout,
// altitude_km,temperature_k,pressure_pa,density_kg_m3,speed_of_sound_m_s, one row per altitude in
// the order given. MODEL is what a mission's environment.atmosphere takes (a name, or an inline
// YAML mapping); ALTITUDE a quantity of length, a bare number in m.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ascent {

struct AtmosphereOptions {
  std::string model;
  std::vector<std::string> altitudes;
};

CLI::App* add_atmosphere_command(CLI::App& app, AtmosphereOptions& options);

// Throws InputError (exit 2) for a bad MODEL or ALTITUDE; nothing is printed then.
int run_atmosphere(const AtmosphereOptions& options);

}  // namespace ascent
