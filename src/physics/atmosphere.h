// Atmosphere models: pure functions of geometric altitude.
#pragma once

#include <vector>

#include "physics/atmosphere_profile.h"
#include "physics/exponential_atmosphere.h"
#include "physics/rally6_atmosphere.h"
#include "physics/table_atmosphere.h"
#include "physics/us1976_atmosphere.h"
#include "settings/mission_settings.h"

namespace ascent {

// The environment's model at geometric altitude h (its parameters from the environment too), as
// the model defines it.
inline AtmosphereSample model_atmosphere(const EnvironmentSettings& environment, double altitude_m) {
  switch (environment.atmosphere) {
    case AtmosphereModel::rally6: return rally6_atmosphere(altitude_m);
    case AtmosphereModel::vacuum: return vacuum_atmosphere();
    case AtmosphereModel::us1976: return us1976_atmosphere(altitude_m);
    case AtmosphereModel::exponential:
      return exponential_atmosphere(environment.exponential_atmosphere, environment.sea_level_pressure_pa, altitude_m);
    case AtmosphereModel::table: return table_atmosphere(*environment.atmosphere_table, altitude_m);
  }
  return vacuum_atmosphere();
}

// environment.density_scale applied to a model's sample: the density multiplied, the pressure and
// the speed of sound (the model's, from its own p and rho) unchanged, as the contract's
// "Dispersions" fixes it. At the default 1 the product is the density itself, bit for bit.
inline AtmosphereSample scaled_density(AtmosphereSample sample, double density_scale) {
  sample.density_kg_m3 *= density_scale;
  return sample;
}

// What the flight flies at geometric altitude h: the model's air, its density scaled.
// Inline: it is the right-hand side's first call, and rally6's arithmetic inlines with it.
inline AtmosphereSample atmosphere(const EnvironmentSettings& environment, double altitude_m) {
  return scaled_density(model_atmosphere(environment, altitude_m), environment.density_scale);
}

// The same with a temperature, for `ascent atmosphere`: the model's own where it has one
// (us1976), else T = p / (rho R_air) (physics/atmosphere_profile.h); NaN in vacuum. The model as
// defined: `ascent atmosphere` prints models, not a mission's dispersed density.
AtmosphereProfile atmosphere_profile(const EnvironmentSettings& environment, double altitude_m);

// The altitudes where the model's p, rho or c jump or kink (its slope jumps), ascending: where
// an integrator must end its steps to keep its order. None for vacuum and exponential.
std::vector<double> atmosphere_edges_m(const EnvironmentSettings& environment);

}  // namespace ascent
