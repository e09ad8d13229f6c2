// A tabulated atmosphere: rows (altitude, pressure, density), read from CSV with the columns
// altitude_km, pressure_pa, density_kg_m3 (see physics/csv_table.h for the format), held as
// plain data in AtmosphereTableSettings (settings/model_settings.h).
//
// Evaluation at geometric altitude h:
//  * inside the table, between rows i and i+1, log(p) and log(rho) are linear in h:
//      s = (h - h_i) / (h_{i+1} - h_i),  p = p_i (p_{i+1}/p_i)^s,  rho = rho_i (rho_{i+1}/rho_i)^s,
//    which is exact for an exponential (isothermal) layer and keeps p, rho > 0 (linear
//    interpolation of p itself over-estimates between rows by up to ~(dh/H)^2/8 and can be far off
//    over sparse rows). At a row the row's own values come back exactly. The result is continuous;
//    its slope jumps at every interior row (a kink), which would cost an integrator its order
//    inside a step, so atmosphere_edges_m() makes every row an event;
//  * below the first row: the first row's values (clamped, not extrapolated: a table that starts
//    above the launch site gives the launch site the lowest tabulated air rather than an
//    unbounded extrapolation);
//  * above the last row: vacuum (p = rho = 0, c and T NaN), the convention rally6 uses above
//    140 km. The last row itself is inside. So the model JUMPS at the last row's altitude unless
//    that row is already ~vacuum; the last row is one of atmosphere_edges_m()'s events.
// c = sqrt(1.4 p / rho) and T = p / (rho R_air) from the interpolated p and rho.
#pragma once

#include <string_view>
#include <vector>

#include "physics/atmosphere_profile.h"
#include "physics/csv_table.h"
#include "settings/model_settings.h"

namespace ascent {

// The table of these rows, with its interval logarithms. At least two rows, altitudes finite and
// strictly increasing, p and rho finite and > 0; throws std::invalid_argument (with the row
// index) otherwise.
AtmosphereTableSettings make_atmosphere_table(std::vector<AtmosphereTableRow> rows);

// The table at geometric altitude h, by the rules above; `table` made by make_atmosphere_table().
AtmosphereProfile table_atmosphere_profile(const AtmosphereTableSettings& table, double altitude_m);
AtmosphereSample table_atmosphere(const AtmosphereTableSettings& table, double altitude_m);

// Parses CSV text (the file's contents; the caller reads the file, relative to the mission file)
// with the columns altitude_km, pressure_pa, density_kg_m3. Throws TableParseError with the line:
// no header / unknown or missing column, a field that is not a finite number, fewer than two
// rows, an altitude not above the previous row's, a pressure or density <= 0.
AtmosphereTableSettings parse_atmosphere_table(std::string_view csv_text);

}  // namespace ascent
