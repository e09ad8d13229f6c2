// Binding the "more models" of the contract: environment.atmosphere and environment.aerodynamics
// (a name, or a mapping with parameters or a CSV table), the integrator block and the launch
// block, with the checks only they need.
#pragma once

#include <string>

#include "loader/block_reader.h"
#include "settings/mission_settings.h"

namespace ascent::loader {

// The environment block's atmosphere and aerodynamics into `e` (its sea_level_pressure already
// bound). A table file is read relative to the directory of `mission_file` ("-" or "<stdin>": the
// working directory); an unreadable file is an InputError at the `file` value, a bad table one
// at the table file's own line.
void bind_models(const BlockReader& environment, const std::string& mission_file, EnvironmentSettings& e);

IntegratorSettings bind_integrator(const BlockReader& integrator);

LaunchSettings bind_launch(const BlockReader& launch);

}  // namespace ascent::loader
