// Aerodynamic coefficients tabulated against Mach number, read from CSV with the columns mach,
// cd0, cdl, lift_slope (see physics/csv_table.h for the format): C_D0, C_DL (the alpha^2 factor
// of Eq. (7)) and dC_L/dalpha per radian of Eq. (8), as AeroCoefficients holds them.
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

namespace ascent {

struct AeroCoefficients;  // physics/aerodynamics.h

struct AeroTableRow {
  double mach = 0.0;
  double zero_lift_drag = 0.0;      // cd0
  double induced_drag = 0.0;        // cdl
  double lift_slope_per_rad = 0.0;  // lift_slope
};

class TableAerodynamics {
 public:
  // At least one row; Mach finite, >= 0 and strictly increasing; coefficients finite, cd0 >= 0.
  // Throws std::invalid_argument (with the row index) otherwise.
  explicit TableAerodynamics(std::vector<AeroTableRow> rows);

  const std::vector<AeroTableRow>& rows() const { return rows_; }
  std::vector<double> mach_breakpoints() const;  // the interior rows' Mach numbers

  AeroTableRow interpolate(double mach) const;  // the row at `mach` (its `mach` field = the argument)
  AeroCoefficients coefficients(double mach) const;

 private:
  std::vector<AeroTableRow> rows_;
};

// Parses CSV text with the columns mach, cd0, cdl, lift_slope. Throws TableParseError with the
// line: no header / unknown or missing column, a field that is not a finite number, no rows, a
// Mach number < 0 or not above the previous row's, cd0 < 0.
TableAerodynamics parse_aerodynamics_table(std::string_view csv_text);

}  // namespace ascent
