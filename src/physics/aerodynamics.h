// Aerodynamic coefficients against Mach number.
#pragma once

#include <vector>

#include "settings/mission_settings.h"

namespace ascent {

struct AeroCoefficients {
  double zero_lift_drag = 0.0;    // C_D0
  double induced_drag = 0.0;      // C_DL, multiplies alpha^2 in Eq. (7)
  double lift_slope_per_rad = 0.0;  // dC_L/dalpha of Eq. (8)
};

// Eq. (10)-(12) as the listing's FORCES evaluates them (the reference page's readings: 4.6 in
// dC_L/dalpha, -0.2818 in C_DL above Mach 1.5).
AeroCoefficients rally6_coefficients(double mach);

// The environment's model at Mach M (its parameters from the environment too).
AeroCoefficients aero_coefficients(const EnvironmentSettings& environment, double mach);

// The Mach numbers where the model's coefficients jump or kink, ascending: where an integrator
// must end its steps to keep its order. rally6: 0.88889, 1.28, 1.5; table: every row (kinks
// inside, clamped beyond the ends); none for none and constant.
std::vector<double> aerodynamic_branch_mach(const EnvironmentSettings& environment);

}  // namespace ascent
