// Everything acting on the vehicle at one instant of a stage of motion: subroutines DEN, TILT,
// MASS and FORCES together, as a pure function of the stage, the environment, time and state.
#pragma once

#include <cmath>
#include <limits>

#include "physics/atmosphere_profile.h"
#include "physics/propulsion.h"
#include "physics/state.h"
#include "physics/tilt.h"
#include "settings/mission_settings.h"

namespace ascent {

// A stage of motion reduced to what the right-hand side needs.
struct StageModel {
  double initial_mass_kg = 0.0;
  double mass_flow_kg_s = 0.0;
  double vacuum_thrust_n = 0.0;
  double thrust_ratio = 1.0;
  double reference_area_m2 = 0.0;  // S = pi d^2 / 4
  bool has_tilt = false;
  TiltSettings tilt;
  // The 3-D model's steering (physics/rotating_earth.h); the planar model reads neither.
  bool has_attitude = false;
  AttitudeSettings attitude;
  // Closed-loop guidance's steering (flight/guided_stage.h writes it each cycle): the body axis
  // unit(lambda + lambda_dot (t - guided_time_s)), t the stage time. Only the 3-D model reads it.
  bool guided = false;
  double guided_lambda[3] = {0.0, 0.0, 0.0};
  double guided_lambda_dot[3] = {0.0, 0.0, 0.0};
  double guided_time_s = 0.0;
  // Stage time up to which the vertical rise may hold (the flight's first tilt window or attitude
  // stage begins there; +inf: never in this stage), set by the flight plan.
  double vertical_until_s = std::numeric_limits<double>::infinity();
  // The thrust at v = 0 exactly (the launch branch). true: the listing's sea-level thrust
  // T_vac / x, what the report's fixed mesh flies in the report's atmosphere. false: Eq. (6) at the launch altitude's
  // pressure, the limit of the thrust as v -> 0+, so the right-hand side has no jump at lift-off
  // (the two differ by (x - 1)/x (1 - p(0)/p_sl) T_vac: 6e-7 of it with rally6's p(0) =
  // 101325.509 Pa, 13 % in vacuum). The exact solution does not depend on the value at one
  // instant, but a fixed step samples it with weight 1/6 over the whole first step: an O(h)
  // error the integrators meant to converge (dopri5, split RK4) must not have.
  bool listing_launch_thrust = true;
};

StageModel make_stage_model(const StageSettings& stage);

struct ForceSample {
  double mass_kg = 0.0;
  double alpha_rad = 0.0;
  double thrust_n = 0.0;
  double drag_n = 0.0;           // Eq. (7): (C_D0 + C_DL alpha^2) q S
  double lift_per_sin_alpha_n = 0.0;  // dC_L/dalpha q S: Eq. (17) multiplies (T + this) by sin(alpha)
  double mach = 0.0;             // NaN where rho = 0
  double dynamic_pressure_pa = 0.0;  // q = rho v^2 / 2
  bool launch_branch = false;    // v = 0 exactly: the listing's special branch
};

ForceSample evaluate_forces(const StageModel& stage, const EnvironmentSettings& environment, double stage_time_s,
                            const State& state);

// evaluate_forces with the atmosphere and the aerodynamics given as callables: air(altitude_m)
// -> AtmosphereSample, aero(mach) -> AeroCoefficients (physics/aerodynamics.h). evaluate_forces
// is this with the environment's models dispatched at every call; a flight loop whose models are
// known before it starts (flight/flight_derivative.h) passes them directly, so the whole
// right-hand side inlines into its RK4 stages: the same arithmetic, in the same order.
template <class Air, class Aero>
inline ForceSample forces_with_models(const StageModel& stage, const EnvironmentSettings& environment,
                                      double stage_time_s, const State& state, Air&& air_at, Aero&& aero_at) {
  ForceSample f;
  f.mass_kg = mass_kg(stage.initial_mass_kg, stage.mass_flow_kg_s, stage_time_s);
  f.alpha_rad = stage.has_tilt ? tilt_alpha_rad(stage.tilt, stage_time_s) : 0.0;
  const double v = state.speed_m_s;

  if (v == 0.0) {
    // Launch branch: no call to DEN or FORCES, sea-level thrust, no aerodynamic force (or, for
    // the converging integrators, the thrust's limit as v -> 0+: see StageModel).
    f.launch_branch = true;
    const AtmosphereSample air = air_at(state.altitude_m);
    f.thrust_n = stage.listing_launch_thrust
                     ? launch_thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio)
                     : thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio, air.pressure_pa, environment.sea_level_pressure_pa);
    f.mach = air.density_kg_m3 > 0.0 ? 0.0 : std::nan("");
    return f;
  }

  const AtmosphereSample air = air_at(state.altitude_m);
  f.thrust_n = thrust_n(stage.vacuum_thrust_n, stage.thrust_ratio, air.pressure_pa, environment.sea_level_pressure_pa);
  if (!(air.density_kg_m3 > 0.0)) {
    f.mach = std::nan("");  // FORCES skips the coefficients where rho = 0
    return f;
  }
  f.mach = v / air.speed_of_sound_m_s;
  f.dynamic_pressure_pa = air.density_kg_m3 * v * v / 2.0;
  const auto c = aero_at(f.mach);
  const double q_s = f.dynamic_pressure_pa * stage.reference_area_m2;
  f.drag_n = (c.zero_lift_drag + c.induced_drag * f.alpha_rad * f.alpha_rad) * q_s;
  f.lift_per_sin_alpha_n = c.lift_slope_per_rad * q_s;
  return f;
}

}  // namespace ascent
