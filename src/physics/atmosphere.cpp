#include "physics/atmosphere.h"

namespace ascent {

AtmosphereProfile atmosphere_profile(const EnvironmentSettings& environment, double altitude_m) {
  switch (environment.atmosphere) {
    case AtmosphereModel::vacuum: return vacuum_profile();
    case AtmosphereModel::us1976: return us1976_profile(altitude_m);
    case AtmosphereModel::exponential:
      return exponential_profile(environment.exponential_atmosphere, environment.sea_level_pressure_pa, altitude_m);
    case AtmosphereModel::table: return table_atmosphere_profile(*environment.atmosphere_table, altitude_m);
    default: break;  // rally6, and every model without a temperature of its own
  }
  const AtmosphereSample s = model_atmosphere(environment, altitude_m);
  return ideal_gas_profile(s.pressure_pa, s.density_kg_m3);
}

std::vector<double> atmosphere_edges_m(const EnvironmentSettings& environment) {
  std::vector<double> edges;
  switch (environment.atmosphere) {
    case AtmosphereModel::rally6:
      // Every y_f of Table 1: jumps at 25, 45, 55, 90, 100, 120 and 140 km (vacuum above), kinks
      // at 10 and 85 km (two layers from the same base with different beta).
      for (const rally6::Layer& layer : rally6::kTable1) edges.push_back(layer.top_km * 1000.0);
      break;
    case AtmosphereModel::us1976: edges = us1976_layer_edges_m(); break;
    case AtmosphereModel::table:
      // Log-linear between rows: a kink at every row, at the first (clamped below) and a jump to
      // vacuum above the last.
      for (const AtmosphereTableRow& row : environment.atmosphere_table->rows) edges.push_back(row.altitude_m);
      break;
    default: break;  // vacuum, exponential and every model smooth in altitude: no edges
  }
  return edges;
}

}  // namespace ascent
