// A command-line value that is a quantity: "<number> <unit>" of the expected kind, or a bare
// number in SI ("185.2 km", "185.2km", "185200"). Shared by the commands that take one.
#pragma once

#include <string>

#include "units/quantity.h"

namespace ascent {

// Throws InputError (file `name`, e.g. "ALTITUDE" or "--perigee-altitude", exit 2) naming the
// units of `kind`.
double quantity_option(const std::string& text, units::Kind kind, const std::string& name);

}  // namespace ascent
