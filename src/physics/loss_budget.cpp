#include "physics/loss_budget.h"

#include <cmath>

#include "physics/wind.h"

namespace ascent {

BudgetedState flight_derivative(const StageModel& stage, const EnvironmentSettings& environment, double t,
                                const BudgetedState& x) {
  const ForceSample f = evaluate_forces(stage, environment, t, x.state);
  BudgetedState d;
  d.state = state_derivative(environment, x.state, f);
  const double r = environment.earth_radius_m + x.state.altitude_m;
  const double gravity = environment.gravitational_parameter_m3_s2 / (r * r);
  d.losses.ideal_m_s = stage.vacuum_thrust_n / f.mass_kg;
  d.losses.gravity_m_s = gravity * std::sin(x.state.flight_path_angle_rad);
  d.losses.drag_m_s = f.drag_n / f.mass_kg;
  d.losses.steering_m_s = f.thrust_n * (1.0 - std::cos(f.alpha_rad)) / f.mass_kg;
  d.losses.back_pressure_m_s = (stage.vacuum_thrust_n - f.thrust_n) / f.mass_kg;
  return d;
}

BudgetedEciState eci_budget_derivative(const StageModel& stage, const EnvironmentSettings& environment,
                                       const LaunchFrame& frame, double t, const BudgetedEciState& x) {
  const EciForceSample f = eci_forces(stage, environment, frame, t, x.state, rises_vertically(stage, t, x.state));
  BudgetedEciState d;
  d.state = eci_state_derivative(environment, x.state, f);
  d.losses.ideal_m_s = stage.vacuum_thrust_n / f.mass_kg;
  d.losses.steering_m_s = f.thrust_n * (1.0 - std::cos(f.alpha_rad)) / f.mass_kg;
  d.losses.back_pressure_m_s = (stage.vacuum_thrust_n - f.thrust_n) / f.mass_kg;
  d.losses.drag_m_s = f.drag_n / f.mass_kg;
  const Vec3 v_rel = air_velocity(environment, x.state);
  const double speed = norm(v_rel);
  // At rest on the pad the flow has no direction: the losses are taken along the thrust axis,
  // the direction the air-relative speed starts to grow in.
  const Vec3 along = speed > 0.0 ? v_rel / speed : f.body_axis;
  const Vec3 omega = earth_rate(environment);
  d.losses.gravity_m_s = -dot(along, gravity_m_s2(environment, x.state.position_m));
  d.losses.rotation_m_s = dot(along, cross(omega, cross(omega, x.state.position_m)));
  if (flies_wind(environment)) {
    const Vec3 w = wind_velocity_m_s(environment, x.state.position_m);
    d.losses.wind_m_s = dot(along, cross(omega, w) + wind_rate_m_s2(environment, x.state.position_m, x.state.velocity_m_s));
  }
  return d;
}

}  // namespace ascent
