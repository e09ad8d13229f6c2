// Aerodynamic coefficients against Mach number.
#pragma once

#include <cmath>
#include <vector>

#include "physics/constant_aerodynamics.h"
#include "physics/table_aerodynamics.h"
#include "settings/mission_settings.h"

namespace ascent {

struct AeroCoefficients {
  double zero_lift_drag = 0.0;    // C_D0
  double induced_drag = 0.0;      // C_DL, multiplies alpha^2 in Eq. (7)
  double lift_slope_per_rad = 0.0;  // dC_L/dalpha of Eq. (8)
};

namespace rally6 {

// The branch points of Eq. (10) (C_D0) and Eq. (11), (12) (dC_L/dalpha, C_DL).
inline constexpr double kLowerBranchMach = 0.88889;
inline constexpr double kUpperBranchMach = 1.28;
inline constexpr double kLiftBranchMach = 1.5;

}  // namespace rally6

// Eq. (10)-(12) as the listing's FORCES evaluates them (the reference page's readings: 4.6 in
// dC_L/dalpha, -0.2818 in C_DL above Mach 1.5). Inline, with the dispatch below, because the
// right-hand side calls it four times per RK4 step.
inline AeroCoefficients rally6_coefficients(double mach) {
  AeroCoefficients c;
  // Eq. (10): branches at M = 0.88889 and M = 1.28 (the lower branch owns the branch point, as
  // the listing's `IF (XM.GT.0.88889)` does). The fit is continuous at 0.88889 to 3e-6 but jumps
  // by -9.7e-4 (-0.16 %) at 1.28: text and listing print the same coefficients, so it stays.
  const double a = mach - 1.14;
  if (mach <= rally6::kLowerBranchMach) {
    c.zero_lift_drag = 0.25 + 0.3773 * std::exp(-16.6426 * a * a);
  } else if (mach <= rally6::kUpperBranchMach) {
    c.zero_lift_drag = 0.6273 - 30.902 * std::pow(std::fabs(a), 3.5);
  } else {
    c.zero_lift_drag = 0.17913 + 0.5318 / mach;
  }
  // Eq. (11), (12): cosines of pi M / 1.1 and pi M / 1.086 (the listing's 2.856 and 2.89281).
  if (mach <= rally6::kLiftBranchMach) {
    c.lift_slope_per_rad = 4.6 - 0.5 * std::cos(M_PI * mach / 1.1);
    c.induced_drag = 1.822 - 0.298 * std::cos(M_PI * mach / 1.086);
  } else {
    c.lift_slope_per_rad = 0.8 + 6.0 / mach;
    c.induced_drag = -0.2818 + 3.2727 / mach;
  }
  return c;
}

// The environment's model at Mach M (its parameters from the environment too).
inline AeroCoefficients aero_coefficients(const EnvironmentSettings& environment, double mach) {
  switch (environment.aerodynamics) {
    case AerodynamicsModel::rally6: return rally6_coefficients(mach);
    case AerodynamicsModel::none: return {};
    case AerodynamicsModel::constant: return constant_coefficients(environment.constant_aerodynamics);
    case AerodynamicsModel::table: return table_coefficients(*environment.aerodynamics_table, mach);
  }
  return {};
}

// The Mach numbers where the model's coefficients jump or kink, ascending: where an integrator
// must end its steps to keep its order. rally6: 0.88889, 1.28, 1.5; table: every row (kinks
// inside, clamped beyond the ends); none for none and constant.
std::vector<double> aerodynamic_branch_mach(const EnvironmentSettings& environment);

}  // namespace ascent
