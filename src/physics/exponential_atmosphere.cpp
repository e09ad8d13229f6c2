#include "physics/exponential_atmosphere.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/atmosphere.h"

namespace ascent {
namespace {

void require_positive(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument(std::string("exponential atmosphere: ") + what + " must be a finite number > 0, got " +
                                std::to_string(value));
}

}  // namespace

void validate(const ExponentialAtmosphereSettings& model) {
  require_positive(model.density_kg_m3, "density");
  require_positive(model.scale_height_m, "scale_height");
}

void validate(const ExponentialAtmosphereSettings& model, double sea_level_pressure_pa) {
  validate(model);
  require_positive(sea_level_pressure_pa, "sea_level_pressure");
}

AtmosphereProfile exponential_profile(const ExponentialAtmosphereSettings& model, double sea_level_pressure_pa,
                                      double altitude_m) {
  const double decay = std::exp(-altitude_m / model.scale_height_m);
  AtmosphereProfile out;
  out.pressure_pa = sea_level_pressure_pa * decay;
  out.density_kg_m3 = model.density_kg_m3 * decay;
  if (!(out.density_kg_m3 > 0.0)) return vacuum_profile();  // underflow far above (h > ~745 H)
  // p / rho without the common factor: the same constant c and T at every altitude.
  const double p_over_rho = sea_level_pressure_pa / model.density_kg_m3;
  out.speed_of_sound_m_s = std::sqrt(kAirGamma * p_over_rho);
  out.temperature_k = p_over_rho / kAirGasConstant;
  return out;
}

AtmosphereSample exponential_atmosphere(const ExponentialAtmosphereSettings& model, double sea_level_pressure_pa,
                                        double altitude_m) {
  const AtmosphereProfile p = exponential_profile(model, sea_level_pressure_pa, altitude_m);
  AtmosphereSample s;
  s.pressure_pa = p.pressure_pa;
  s.density_kg_m3 = p.density_kg_m3;
  s.speed_of_sound_m_s = p.speed_of_sound_m_s;
  return s;
}

}  // namespace ascent
