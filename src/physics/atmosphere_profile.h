// What atmosphere models return: the three numbers the flight needs (AtmosphereSample) and, from
// the added models (us1976, exponential, table), the same plus a temperature, which
// `ascent atmosphere` prints (AtmosphereProfile).
//
// The model headers (us1976_atmosphere.h, exponential_atmosphere.h, table_atmosphere.h) build on
// this one, not on physics/atmosphere.h: that one includes them for its dispatch.
#pragma once

#include <cmath>
#include <limits>

namespace ascent {

struct AtmosphereSample {
  double pressure_pa = 0.0;
  double density_kg_m3 = 0.0;
  double speed_of_sound_m_s = 0.0;  // NaN where rho = 0 (undefined)
};

inline AtmosphereSample vacuum_atmosphere() { return {0.0, 0.0, std::numeric_limits<double>::quiet_NaN()}; }

struct AtmosphereProfile {
  double pressure_pa = 0.0;
  double density_kg_m3 = 0.0;
  double speed_of_sound_m_s = 0.0;  // NaN where rho = 0 (undefined), as in AtmosphereSample
  double temperature_k = 0.0;       // NaN where rho = 0
};

// The ratio of specific heats every model uses for c = sqrt(gamma p / rho): Eq. (14)'s 1.4.
inline constexpr double kAirGamma = 1.4;

// The specific gas constant of air, R* / M0 with the US Standard Atmosphere 1976 values
// (8.31432e3 J/(kmol K) / 28.9644 kg/kmol = 287.0531 J/(kg K)): the exponential and table models
// report T = p / (rho R_air), the temperature an ideal gas with that p and rho would have.
inline constexpr double kAirGasConstant = 8.31432e3 / 28.9644;

inline AtmosphereProfile vacuum_profile() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {0.0, 0.0, nan, nan};
}

// p and rho given: c = sqrt(1.4 p / rho), T = p / (rho R_air); vacuum when rho <= 0.
inline AtmosphereProfile ideal_gas_profile(double pressure_pa, double density_kg_m3) {
  if (!(density_kg_m3 > 0.0)) return vacuum_profile();
  AtmosphereProfile out;
  out.pressure_pa = pressure_pa;
  out.density_kg_m3 = density_kg_m3;
  out.speed_of_sound_m_s = std::sqrt(kAirGamma * pressure_pa / density_kg_m3);
  out.temperature_k = pressure_pa / (density_kg_m3 * kAirGasConstant);
  return out;
}

}  // namespace ascent
