// Aerodynamic coefficients tabulated against Mach number, read from CSV with the columns mach,
// cd0, cdl, lift_slope (see physics/csv_table.h for the format): C_D0, C_DL (the alpha^2 factor
// of Eq. (7)) and dC_L/dalpha per radian of Eq. (8), as AeroCoefficients holds them; held as
// plain data in AerodynamicsTableSettings (settings/model_settings.h).
//
// Evaluation at Mach M:
//  * inside the table: each coefficient linear in M between neighbouring rows; a row's own values
//    come back exactly at its Mach number. Continuous, with a slope jump (kink) at interior rows:
//    mach_breakpoints() lists them, and the flight makes each one an event;
//  * outside: clamped to the first row below the first Mach number and to the last row above the
//    last (constant extrapolation: bounded, and what a table that ends at, say, Mach 10 means for
//    a faster vehicle is the designer's last known value, not a straight-line trend);
//  * NaN Mach (rho = 0, where FORCES skips the coefficients anyway): NaN coefficients.
// One row is allowed (a constant model).
#pragma once

#include <string_view>
#include <vector>

#include "physics/csv_table.h"
#include "settings/model_settings.h"

namespace ascent {

struct AeroCoefficients;  // physics/aerodynamics.h, which includes this header for its dispatch

// The table of these rows. At least one row; Mach finite, >= 0 and strictly increasing;
// coefficients finite, cd0 >= 0. Throws std::invalid_argument (with the row index) otherwise.
AerodynamicsTableSettings make_aerodynamics_table(std::vector<AeroTableRow> rows);

std::vector<double> mach_breakpoints(const AerodynamicsTableSettings& table);  // the interior rows' Mach numbers

// The row at `mach` (its `mach` field = the argument), and its coefficients, by the rules above.
AeroTableRow interpolate(const AerodynamicsTableSettings& table, double mach);
AeroCoefficients table_coefficients(const AerodynamicsTableSettings& table, double mach);

// Parses CSV text with the columns mach, cd0, cdl, lift_slope. Throws TableParseError with the
// line: no header / unknown or missing column, a field that is not a finite number, no rows, a
// Mach number < 0 or not above the previous row's, cd0 < 0.
AerodynamicsTableSettings parse_aerodynamics_table(std::string_view csv_text);

}  // namespace ascent
