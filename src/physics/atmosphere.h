// Atmosphere models: pure functions of geometric altitude.
#pragma once

#include <vector>

#include "physics/atmosphere_profile.h"
#include "settings/mission_settings.h"

namespace ascent {

struct AtmosphereSample {
  double pressure_pa = 0.0;
  double density_kg_m3 = 0.0;
  double speed_of_sound_m_s = 0.0;  // NaN where rho = 0 (undefined)
};

// Eq. (14), (15) with Table 1 as the PDP-11/70 listing's DATA statements hold it; vacuum above
// 140 km. Layer i covers y_f(i-1) < y <= y_f(i); the first layer also covers y <= 0.
AtmosphereSample rally6_atmosphere(double altitude_m);

AtmosphereSample vacuum_atmosphere();

// The environment's model at geometric altitude h (its parameters from the environment too).
AtmosphereSample atmosphere(const EnvironmentSettings& environment, double altitude_m);

// The same with a temperature, for `ascent atmosphere`: the model's own where it has one
// (us1976), else T = p / (rho R_air) (physics/atmosphere_profile.h); NaN in vacuum.
AtmosphereProfile atmosphere_profile(const EnvironmentSettings& environment, double altitude_m);

// The altitudes where the model's p, rho or c jump or kink (its slope jumps), ascending: where
// an integrator must end its steps to keep its order. None for vacuum and exponential.
std::vector<double> atmosphere_edges_m(const EnvironmentSettings& environment);

}  // namespace ascent
