// Constant aerodynamic coefficients: C_D0 and dC_L/dalpha fixed, no induced drag (C_DL = 0).
// The mission's `{model: constant, drag_coefficient: 0.5, lift_slope: 0}`. Smooth: no events.
// physics/aerodynamics.h includes this header for its dispatch, so AeroCoefficients is
// forward-declared and the evaluation lives in constant_aerodynamics.cpp.
#pragma once

#include "settings/model_settings.h"

namespace ascent {

struct AeroCoefficients;  // physics/aerodynamics.h

// Throws std::invalid_argument unless both are finite and the drag coefficient is >= 0.
void validate(const ConstantAerodynamicsSettings& model);

// {C_D0 = drag_coefficient, C_DL = 0, dC_L/dalpha = lift_slope_per_rad} at every Mach number.
AeroCoefficients constant_coefficients(const ConstantAerodynamicsSettings& model);

}  // namespace ascent
