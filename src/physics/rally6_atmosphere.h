// The report's atmosphere: Eq. (14), (15) with Table 1 as the PDP-11/70 listing's DATA statements
// hold it; vacuum above 140 km. Inline, with the table, because it is evaluated four times per RK4
// step: the call and the spills around it cost as much as the arithmetic outside pow.
#pragma once

#include <cmath>

#include "physics/atmosphere_profile.h"

namespace ascent {
namespace rally6 {

// Table 1 in the listing's own units: km, g/cm^3, 1/km, dyn/cm^2. The -2/(R + y0) column is the
// printed one (its fourth row differs from the formula by 1e-6 relative in rho; the printed value
// is what reproduces Appendix D).
struct Layer {
  double top_km;           // y_f
  double base_km;          // y0
  double density_g_cm3;    // rho0
  double curvature_per_km; // -2/(R + y0)
  double scale_height_km;  // H0
  double beta;             // scale-height gradient
  double pressure_dyn_cm2; // p0
};

inline constexpr Layer kTable1[] = {
    {10, 10, 4.176e-4, -3.1308e-4, 6.4087, -2.0378e-1, 2.614e5},
    {25, 10, 4.176e-4, -3.1308e-4, 6.4087, 2.0064e-3, 2.614e5},
    {45, 25, 4.048e-5, -3.1235e-4, 6.4388, 6.994e-2, 2.534e4},
    {55, 55, 5.650e-7, -3.1099e-4, 7.8707, 2.4469e-3, 4.283e2},
    {85, 85, 9.193e-9, -3.0945e-4, 5.7235, -7.2257e-2, 5.02},
    {90, 85, 9.193e-9, -3.0945e-4, 5.7235, 1.7711e-3, 5.02},
    {100, 90, 3.842e-9, -3.0921e-4, 5.7323, 6.1446e-2, 2.098},
    {120, 100, 6.642e-10, -3.0873e-4, 6.3487, 2.6826e-1, 4.005e-1},
    {140, 120, 3.613e-11, -3.0778e-4, 10.7986, 2.3350e-1, 4.324e-2},
};

}  // namespace rally6

// Layer i covers y_f(i-1) < y <= y_f(i); the first layer also covers y <= 0.
inline AtmosphereSample rally6_atmosphere(double altitude_m) {
  const double y_km = altitude_m / 1000.0;
  for (const rally6::Layer& layer : rally6::kTable1) {
    if (y_km > layer.top_km) continue;
    // Eq. (15): H = H0 + beta (y - y0), p = p0 (H0/H)^(1/beta),
    // rho = rho0 (H0/H)^((1+beta)/beta) / (1 - 2 (y - y0)/(R + y0)). (1+beta)/beta = 1/beta + 1,
    // so rho's power is p's times H0/H: one pow per evaluation instead of two, the most costly
    // call of the right-hand side. It rounds once more than pow(H0/H, (1+beta)/beta) did, which
    // moves rho by at most an ulp or two (a few 1e-16 relative).
    const double dy_km = y_km - layer.base_km;
    const double ratio = layer.scale_height_km / (layer.scale_height_km + layer.beta * dy_km);
    const double pressure_factor = std::pow(ratio, 1.0 / layer.beta);
    const double density_g_cm3 =
        layer.density_g_cm3 / (1.0 + layer.curvature_per_km * dy_km) * (pressure_factor * ratio);
    const double pressure_dyn_cm2 = layer.pressure_dyn_cm2 * pressure_factor;
    AtmosphereSample sample;
    sample.density_kg_m3 = density_g_cm3 * 1000.0;
    sample.pressure_pa = pressure_dyn_cm2 / 10.0;
    sample.speed_of_sound_m_s = std::sqrt(kAirGamma * sample.pressure_pa / sample.density_kg_m3);  // Eq. (14)
    return sample;
  }
  return vacuum_atmosphere();  // the report: above 140 km, rho = p = 0
}

}  // namespace ascent
