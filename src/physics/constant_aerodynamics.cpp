#include "physics/constant_aerodynamics.h"

#include <cmath>
#include <stdexcept>

#include "physics/aerodynamics.h"

namespace ascent {

void validate(const ConstantAerodynamicsSettings& model) {
  if (!(std::isfinite(model.drag_coefficient) && model.drag_coefficient >= 0.0))
    throw std::invalid_argument("constant aerodynamics: drag_coefficient must be a finite number >= 0");
  if (!std::isfinite(model.lift_slope_per_rad))
    throw std::invalid_argument("constant aerodynamics: lift_slope must be a finite number");
}

AeroCoefficients constant_coefficients(const ConstantAerodynamicsSettings& model) {
  AeroCoefficients c;
  c.zero_lift_drag = model.drag_coefficient;
  c.induced_drag = 0.0;
  c.lift_slope_per_rad = model.lift_slope_per_rad;
  return c;
}

}  // namespace ascent
