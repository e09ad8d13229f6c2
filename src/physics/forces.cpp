#include "physics/forces.h"

#include <cmath>

#include "physics/aerodynamics.h"
#include "physics/atmosphere.h"
#include "physics/propulsion.h"
#include "physics/tilt.h"

namespace ascent {

StageModel make_stage_model(const StageSettings& stage) {
  StageModel model;
  model.initial_mass_kg = stage.initial_mass_kg;
  model.mass_flow_kg_s = stage.mass_flow_kg_s;
  model.vacuum_thrust_n = stage.vacuum_thrust_n;
  model.thrust_ratio = stage.thrust_ratio;
  model.reference_area_m2 = M_PI * stage.diameter_m * stage.diameter_m / 4.0;
  model.has_tilt = stage.tilt.has_value();
  if (stage.tilt) model.tilt = *stage.tilt;
  model.has_attitude = stage.attitude.has_value();
  if (stage.attitude) model.attitude = *stage.attitude;
  return model;
}

ForceSample evaluate_forces(const StageModel& stage, const EnvironmentSettings& environment, double stage_time_s,
                            const State& state) {
  ForceSample f;
  f.mass_kg = mass_kg(stage.initial_mass_kg, stage.mass_flow_kg_s, stage_time_s);
  f.alpha_rad = stage.has_tilt ? tilt_alpha_rad(stage.tilt, stage_time_s) : 0.0;
  const double v = state.speed_m_s;

  if (v == 0.0) {
    // Launch branch: no call to DEN or FORCES, sea-level thrust, no aerodynamic force (or, for
    // the converging integrators, the thrust's limit as v -> 0+: see StageModel).
    f.launch_branch = true;
    const AtmosphereSample air = atmosphere(environment, state.altitude_m);
    f.thrust_n = stage.listing_launch_thrust
                     ? launch_thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio)
                     : thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio, air.pressure_pa, environment.sea_level_pressure_pa);
    f.mach = air.density_kg_m3 > 0.0 ? 0.0 : std::nan("");
    return f;
  }

  const AtmosphereSample air = atmosphere(environment, state.altitude_m);
  f.thrust_n = thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio, air.pressure_pa, environment.sea_level_pressure_pa);
  if (!(air.density_kg_m3 > 0.0)) {
    f.mach = std::nan("");  // FORCES skips the coefficients where rho = 0
    return f;
  }
  f.mach = v / air.speed_of_sound_m_s;
  f.dynamic_pressure_pa = air.density_kg_m3 * v * v / 2.0;
  const AeroCoefficients c = aero_coefficients(environment, f.mach);
  const double q_s = f.dynamic_pressure_pa * stage.reference_area_m2;
  f.drag_n = (c.zero_lift_drag + c.induced_drag * f.alpha_rad * f.alpha_rad) * q_s;
  f.lift_per_sin_alpha_n = c.lift_slope_per_rad * q_s;
  return f;
}

}  // namespace ascent
