#include "physics/atmosphere.h"

#include <cmath>
#include <limits>

#include "physics/exponential_atmosphere.h"
#include "physics/table_atmosphere.h"
#include "physics/us1976_atmosphere.h"

namespace ascent {
namespace {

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

constexpr Layer kTable1[] = {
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

constexpr double kGammaAir = 1.4;  // Eq. (14)

}  // namespace

AtmosphereSample vacuum_atmosphere() {
  return {0.0, 0.0, std::numeric_limits<double>::quiet_NaN()};
}

AtmosphereSample rally6_atmosphere(double altitude_m) {
  const double y_km = altitude_m / 1000.0;
  for (const Layer& layer : kTable1) {
    if (y_km > layer.top_km) continue;
    // Eq. (15): H = H0 + beta (y - y0), p = p0 (H0/H)^(1/beta),
    // rho = rho0 (H0/H)^((1+beta)/beta) / (1 - 2 (y - y0)/(R + y0)).
    const double dy_km = y_km - layer.base_km;
    const double ratio = layer.scale_height_km / (layer.scale_height_km + layer.beta * dy_km);
    const double density_g_cm3 =
        layer.density_g_cm3 / (1.0 + layer.curvature_per_km * dy_km) * std::pow(ratio, (1.0 + layer.beta) / layer.beta);
    const double pressure_dyn_cm2 = layer.pressure_dyn_cm2 * std::pow(ratio, 1.0 / layer.beta);
    AtmosphereSample sample;
    sample.density_kg_m3 = density_g_cm3 * 1000.0;
    sample.pressure_pa = pressure_dyn_cm2 / 10.0;
    sample.speed_of_sound_m_s = std::sqrt(kGammaAir * sample.pressure_pa / sample.density_kg_m3);
    return sample;
  }
  return vacuum_atmosphere();  // the report: above 140 km, rho = p = 0
}

AtmosphereSample atmosphere(const EnvironmentSettings& environment, double altitude_m) {
  switch (environment.atmosphere) {
    case AtmosphereModel::rally6: return rally6_atmosphere(altitude_m);
    case AtmosphereModel::vacuum: return vacuum_atmosphere();
    case AtmosphereModel::us1976: return us1976_atmosphere(altitude_m);
    case AtmosphereModel::exponential:
      return exponential_atmosphere(environment.exponential_atmosphere, environment.sea_level_pressure_pa, altitude_m);
    case AtmosphereModel::table: return environment.atmosphere_table->sample(altitude_m);
  }
  return vacuum_atmosphere();
}

AtmosphereProfile atmosphere_profile(const EnvironmentSettings& environment, double altitude_m) {
  switch (environment.atmosphere) {
    case AtmosphereModel::rally6: {
      const AtmosphereSample s = rally6_atmosphere(altitude_m);
      return ideal_gas_profile(s.pressure_pa, s.density_kg_m3);
    }
    case AtmosphereModel::vacuum: return vacuum_profile();
    case AtmosphereModel::us1976: return us1976_profile(altitude_m);
    case AtmosphereModel::exponential:
      return exponential_profile(environment.exponential_atmosphere, environment.sea_level_pressure_pa, altitude_m);
    case AtmosphereModel::table: return environment.atmosphere_table->profile(altitude_m);
  }
  return vacuum_profile();
}

std::vector<double> atmosphere_edges_m(const EnvironmentSettings& environment) {
  std::vector<double> edges;
  switch (environment.atmosphere) {
    case AtmosphereModel::rally6:
      // Every y_f of Table 1: jumps at 25, 45, 55, 90, 100, 120 and 140 km (vacuum above), kinks
      // at 10 and 85 km (two layers from the same base with different beta).
      for (const Layer& layer : kTable1) edges.push_back(layer.top_km * 1000.0);
      break;
    case AtmosphereModel::us1976: edges = us1976_layer_edges_m(); break;
    case AtmosphereModel::table:
      // Log-linear between rows: a kink at every row, at the first (clamped below) and a jump to
      // vacuum above the last.
      for (const AtmosphereTableRow& row : environment.atmosphere_table->rows()) edges.push_back(row.altitude_m);
      break;
    case AtmosphereModel::vacuum:
    case AtmosphereModel::exponential: break;
  }
  return edges;
}

}  // namespace ascent
