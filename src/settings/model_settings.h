// The parameters of the atmosphere and aerodynamics models a mission can choose, as plain data:
// what the loader binds (and reads from table files), what the physics models evaluate
// (physics/exponential_atmosphere.h, table_atmosphere.h, constant_aerodynamics.h,
// table_aerodynamics.h). Nothing here reads a file or evaluates a model.
#pragma once

#include <vector>

namespace ascent {

// rho = rho0 e^(-h/H), p = p_sl e^(-h/H) (physics/exponential_atmosphere.h).
struct ExponentialAtmosphereSettings {
  double density_kg_m3 = 0.0;   // rho0, at h = 0; the mission's `density`
  double scale_height_m = 0.0;  // H; the mission's `scale_height`
};

// Constant coefficients, no induced drag (physics/constant_aerodynamics.h).
struct ConstantAerodynamicsSettings {
  double drag_coefficient = 0.0;    // C_D0
  double lift_slope_per_rad = 0.0;  // dC_L/dalpha; the mission's `lift_slope`, per radian
};

struct AtmosphereTableRow {
  double altitude_m = 0.0;  // SI here; the file's column is altitude_km
  double pressure_pa = 0.0;
  double density_kg_m3 = 0.0;
};

// A tabulated atmosphere, rows by increasing altitude (physics/table_atmosphere.h). Made by
// make_atmosphere_table(), which checks the rows and fills the interval logarithms with them:
// they belong to the table, computed once when it is read, so that no flight recomputes them at
// every evaluation.
struct AtmosphereTableSettings {
  std::vector<AtmosphereTableRow> rows;
  std::vector<double> log_pressure_ratio;  // ln(p_{i+1}/p_i), one per interval (rows - 1)
  std::vector<double> log_density_ratio;   // ln(rho_{i+1}/rho_i), one per interval
};

struct AeroTableRow {
  double mach = 0.0;
  double zero_lift_drag = 0.0;      // cd0
  double induced_drag = 0.0;        // cdl
  double lift_slope_per_rad = 0.0;  // lift_slope
};

// Aerodynamic coefficients tabulated against Mach number, rows by increasing Mach number
// (physics/table_aerodynamics.h). Made by make_aerodynamics_table(), which checks the rows.
struct AerodynamicsTableSettings {
  std::vector<AeroTableRow> rows;
};

}  // namespace ascent
