// An isothermal exponential atmosphere: rho = rho0 e^(-h/H), p = p_sl e^(-h/H), c = sqrt(1.4 p/rho).
//
// p_sl is the environment's sea_level_pressure (EnvironmentSettings::sea_level_pressure_pa), so
// Eq. (6)'s p(y)/p(0) is exactly e^(-h/H) and the thrust sees the same sea level the model does.
// Because p and rho share the scale height, p/rho = p_sl/rho0 at every altitude: c and the
// reported temperature T = p/(rho R_air) are constants. The formula holds for every h: below 0
// it grows (no clamp), above it decays towards, never reaching, vacuum. It is smooth: no events.
#pragma once

#include "physics/atmosphere_profile.h"
#include "settings/model_settings.h"

namespace ascent {

struct AtmosphereSample;  // physics/atmosphere.h

// Throws std::invalid_argument naming the field unless both are finite and > 0 (and the
// sea-level pressure, when given, too).
void validate(const ExponentialAtmosphereSettings& model);
void validate(const ExponentialAtmosphereSettings& model, double sea_level_pressure_pa);

AtmosphereProfile exponential_profile(const ExponentialAtmosphereSettings& model, double sea_level_pressure_pa,
                                      double altitude_m);

AtmosphereSample exponential_atmosphere(const ExponentialAtmosphereSettings& model, double sea_level_pressure_pa,
                                        double altitude_m);

}  // namespace ascent
