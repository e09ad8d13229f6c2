#include "physics/table_aerodynamics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "physics/aerodynamics.h"

namespace ascent {

AerodynamicsTableSettings make_aerodynamics_table(std::vector<AeroTableRow> rows) {
  if (rows.empty()) throw std::invalid_argument("aerodynamics table: needs at least one row");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const AeroTableRow& r = rows[i];
    const std::string where = "aerodynamics table row " + std::to_string(i + 1) + ": ";
    if (!(std::isfinite(r.mach) && r.mach >= 0.0)) throw std::invalid_argument(where + "mach must be finite and >= 0");
    if (i > 0 && !(r.mach > rows[i - 1].mach))
      throw std::invalid_argument(where + "mach must be above the previous row's");
    if (!(std::isfinite(r.zero_lift_drag) && r.zero_lift_drag >= 0.0))
      throw std::invalid_argument(where + "cd0 must be finite and >= 0");
    if (!std::isfinite(r.induced_drag)) throw std::invalid_argument(where + "cdl must be finite");
    if (!std::isfinite(r.lift_slope_per_rad)) throw std::invalid_argument(where + "lift_slope must be finite");
  }
  return {std::move(rows)};
}

std::vector<double> mach_breakpoints(const AerodynamicsTableSettings& table) {
  const std::vector<AeroTableRow>& rows = table.rows;
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < rows.size(); ++i) out.push_back(rows[i].mach);
  return out;
}

AeroTableRow interpolate(const AerodynamicsTableSettings& table, double mach) {
  const std::vector<AeroTableRow>& rows = table.rows;
  if (std::isnan(mach)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  AeroTableRow out;
  if (mach <= rows.front().mach) {
    out = rows.front();
  } else if (mach >= rows.back().mach) {
    out = rows.back();
  } else {
    const auto above = std::upper_bound(rows.begin(), rows.end(), mach,
                                        [](double m, const AeroTableRow& r) { return m < r.mach; });
    const AeroTableRow& hi = *above;
    const AeroTableRow& lo = *(above - 1);
    const double s = (mach - lo.mach) / (hi.mach - lo.mach);  // 0 exactly at a row
    out.zero_lift_drag = lo.zero_lift_drag + s * (hi.zero_lift_drag - lo.zero_lift_drag);
    out.induced_drag = lo.induced_drag + s * (hi.induced_drag - lo.induced_drag);
    out.lift_slope_per_rad = lo.lift_slope_per_rad + s * (hi.lift_slope_per_rad - lo.lift_slope_per_rad);
  }
  out.mach = mach;
  return out;
}

AeroCoefficients table_coefficients(const AerodynamicsTableSettings& table, double mach) {
  const AeroTableRow r = interpolate(table, mach);
  AeroCoefficients c;
  c.zero_lift_drag = r.zero_lift_drag;
  c.induced_drag = r.induced_drag;
  c.lift_slope_per_rad = r.lift_slope_per_rad;
  return c;
}

AerodynamicsTableSettings parse_aerodynamics_table(std::string_view csv_text) {
  const std::vector<CsvRow> csv = parse_numeric_csv(csv_text, {"mach", "cd0", "cdl", "lift_slope"});
  if (csv.empty()) throw TableParseError(0, "an aerodynamics table needs at least one row, found none");
  std::vector<AeroTableRow> rows;
  rows.reserve(csv.size());
  for (std::size_t i = 0; i < csv.size(); ++i) {
    const CsvRow& r = csv[i];
    if (!(r.values[0] >= 0.0)) throw TableParseError(r.line, "mach must be >= 0");
    if (i > 0 && !(r.values[0] > csv[i - 1].values[0]))
      throw TableParseError(r.line, "mach must increase strictly from row to row (previous row, line " +
                                        std::to_string(csv[i - 1].line) + ")");
    if (!(r.values[1] >= 0.0)) throw TableParseError(r.line, "cd0 must be >= 0");
    rows.push_back({r.values[0], r.values[1], r.values[2], r.values[3]});
  }
  return make_aerodynamics_table(std::move(rows));
}

}  // namespace ascent
