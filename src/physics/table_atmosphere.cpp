#include "physics/table_atmosphere.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace ascent {

AtmosphereTableSettings make_atmosphere_table(std::vector<AtmosphereTableRow> rows) {
  if (rows.size() < 2) throw std::invalid_argument("atmosphere table: needs at least two rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const AtmosphereTableRow& r = rows[i];
    const std::string where = "atmosphere table row " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(r.altitude_m)) throw std::invalid_argument(where + "altitude is not finite");
    if (!(std::isfinite(r.pressure_pa) && r.pressure_pa > 0.0))
      throw std::invalid_argument(where + "pressure must be finite and > 0");
    if (!(std::isfinite(r.density_kg_m3) && r.density_kg_m3 > 0.0))
      throw std::invalid_argument(where + "density must be finite and > 0");
    if (i > 0 && !(r.altitude_m > rows[i - 1].altitude_m))
      throw std::invalid_argument(where + "altitude must be above the previous row's");
  }
  AtmosphereTableSettings table;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    table.log_pressure_ratio.push_back(std::log(rows[i + 1].pressure_pa / rows[i].pressure_pa));
    table.log_density_ratio.push_back(std::log(rows[i + 1].density_kg_m3 / rows[i].density_kg_m3));
  }
  table.rows = std::move(rows);
  return table;
}

AtmosphereProfile table_atmosphere_profile(const AtmosphereTableSettings& table, double altitude_m) {
  const std::vector<AtmosphereTableRow>& rows = table.rows;
  if (std::isnan(altitude_m)) return vacuum_profile();
  if (altitude_m <= rows.front().altitude_m) return ideal_gas_profile(rows.front().pressure_pa, rows.front().density_kg_m3);
  if (altitude_m > rows.back().altitude_m) return vacuum_profile();
  if (altitude_m == rows.back().altitude_m) return ideal_gas_profile(rows.back().pressure_pa, rows.back().density_kg_m3);
  // The interval [h_i, h_{i+1}) holding h: s = 0 exactly at a row, so rows come back unchanged.
  const auto above = std::upper_bound(rows.begin(), rows.end(), altitude_m,
                                      [](double h, const AtmosphereTableRow& r) { return h < r.altitude_m; });
  const std::size_t i = static_cast<std::size_t>(above - rows.begin()) - 1;
  const AtmosphereTableRow& lo = rows[i];
  const double s = (altitude_m - lo.altitude_m) / (rows[i + 1].altitude_m - lo.altitude_m);
  return ideal_gas_profile(lo.pressure_pa * std::exp(s * table.log_pressure_ratio[i]),
                           lo.density_kg_m3 * std::exp(s * table.log_density_ratio[i]));
}

AtmosphereSample table_atmosphere(const AtmosphereTableSettings& table, double altitude_m) {
  const AtmosphereProfile p = table_atmosphere_profile(table, altitude_m);
  AtmosphereSample s;
  s.pressure_pa = p.pressure_pa;
  s.density_kg_m3 = p.density_kg_m3;
  s.speed_of_sound_m_s = p.speed_of_sound_m_s;
  return s;
}

AtmosphereTableSettings parse_atmosphere_table(std::string_view csv_text) {
  const std::vector<CsvRow> csv = parse_numeric_csv(csv_text, {"altitude_km", "pressure_pa", "density_kg_m3"});
  if (csv.size() < 2)
    throw TableParseError(csv.empty() ? 0 : csv.back().line,
                          "an atmosphere table needs at least two rows, found " + std::to_string(csv.size()));
  std::vector<AtmosphereTableRow> rows;
  rows.reserve(csv.size());
  for (std::size_t i = 0; i < csv.size(); ++i) {
    const CsvRow& r = csv[i];
    const double altitude_km = r.values[0];
    if (!(r.values[1] > 0.0)) throw TableParseError(r.line, "pressure_pa must be > 0 (log interpolation)");
    if (!(r.values[2] > 0.0)) throw TableParseError(r.line, "density_kg_m3 must be > 0 (log interpolation)");
    if (i > 0 && !(altitude_km > csv[i - 1].values[0]))
      throw TableParseError(r.line, "altitude_km must increase strictly from row to row (previous row, line " +
                                        std::to_string(csv[i - 1].line) + ")");
    rows.push_back({altitude_km * 1000.0, r.values[1], r.values[2]});
  }
  // Distinct km values can still collide after the conversion to m only in the last ulp of huge
  // numbers; make_atmosphere_table re-checks and would say so.
  return make_atmosphere_table(std::move(rows));
}

}  // namespace ascent
