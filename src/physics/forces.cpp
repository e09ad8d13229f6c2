#include "physics/forces.h"

#include <cmath>

#include "physics/aerodynamics.h"
#include "physics/atmosphere.h"

namespace ascent {

StageModel make_stage_model(const StageSettings& stage) {
  StageModel model;
  model.initial_mass_kg = stage.initial_mass_kg;
  // Flown, not stated: thrust_scale scales thrust and flow together, isp_scale the thrust alone
  // (contract, "Closed-loop guidance"). At 1 they are the stated numbers, bit for bit (x * 1 == x).
  const double thrust_scale = stage.thrust_scale * stage.vehicle_thrust_scale;
  const double isp_scale = stage.isp_scale * stage.vehicle_isp_scale;
  model.mass_flow_kg_s = stage.mass_flow_kg_s * thrust_scale;
  model.vacuum_thrust_n = stage.vacuum_thrust_n * (thrust_scale * isp_scale);
  model.thrust_ratio = stage.thrust_ratio;
  model.reference_area_m2 = M_PI * stage.diameter_m * stage.diameter_m / 4.0;
  model.has_tilt = stage.tilt.has_value();
  if (stage.tilt) model.tilt = *stage.tilt;
  model.has_attitude = stage.attitude.has_value();
  if (stage.attitude) {
    model.attitude = *stage.attitude;
    // Stretched tables: fractions of the duration become stage times here, once per plan, so
    // the steering, its breakpoints and the plan's comparison all see times.
    if (model.attitude.stretch) {
      for (AttitudeNode& node : model.attitude.pitch) node.time_s *= stage.duration_s;
      for (AttitudeNode& node : model.attitude.heading) node.time_s *= stage.duration_s;
    }
  }
  return model;
}

ForceSample evaluate_forces(const StageModel& stage, const EnvironmentSettings& environment, double stage_time_s,
                            const State& state) {
  return forces_with_models(
      stage, environment, stage_time_s, state, [&](double altitude_m) { return atmosphere(environment, altitude_m); },
      [&](double mach) { return aero_coefficients(environment, mach); });
}

}  // namespace ascent
