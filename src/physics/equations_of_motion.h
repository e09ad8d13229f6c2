// Eq. (16), (17), (19), (20): planar motion over a stationary spherical Earth, inverse-square
// gravity. Subroutines VINCR, PSINCR, ALT and GRRG.
#pragma once

#include <cmath>

#include "physics/forces.h"
#include "physics/state.h"
#include "settings/mission_settings.h"

namespace ascent {

// sin(x) without the call where x is zero: sin(+-0) is +-0 exactly (C's Annex F, which glibc
// follows), and x itself is that zero, sign included, so the bits are the same. Eq. (17)'s
// sin(alpha) is 0 wherever no tilt acts, in 88 % of Run 1's right-hand sides, and the libm call is
// a quarter of what a right-hand side costs.
inline double sin_or_zero(double x) { return x == 0.0 ? x : std::sin(x); }

// d/dt of the state, given the forces already evaluated at this instant. Inline, as the
// integrators' loops call it: four times per RK4 step.
inline State state_derivative(const EnvironmentSettings& environment, const State& state, const ForceSample& forces) {
  const double v = state.speed_m_s;
  const double psi = state.flight_path_angle_rad;
  const double r = environment.earth_radius_m + state.altitude_m;
  const double gravity = environment.gravitational_parameter_m3_s2 / (r * r);
  const double alpha = forces.alpha_rad;

  State d;
  // Eq. (16), VINCR: with alpha = 0 the listing takes T - D without a cosine.
  const double axial = alpha == 0.0 ? forces.thrust_n - forces.drag_n : forces.thrust_n * std::cos(alpha) - forces.drag_n;
  d.speed_m_s = axial / forces.mass_kg - gravity * std::sin(psi);
  if (forces.launch_branch) return d;  // the launch branch: psi, y and x do not change while v = 0

  // cos(psi) as sin(pi/2 - psi), as the PDP-11/70 version does: exactly 0 in the vertical rise,
  // which is an unstable equilibrium of Eq. (17) that cos() of the double nearest pi/2 would seed.
  // The fall after an apex (psi = -pi/2, flight/apex.h) is vertical too, and sin(pi) is not 0.
  const double cos_psi = psi == -M_PI / 2.0 ? 0.0 : std::sin(M_PI / 2.0 - psi);
  // Eq. (17), PSINCR.
  d.flight_path_angle_rad = -(gravity / v - v / r) * cos_psi +
                            (forces.thrust_n + forces.lift_per_sin_alpha_n) * sin_or_zero(alpha) / (forces.mass_kg * v);
  d.altitude_m = v * std::sin(psi);                            // Eq. (19), ALT
  d.range_m = v * cos_psi * environment.earth_radius_m / r;  // Eq. (20), GRRG
  return d;
}

// The right-hand side the integrators call: f(stage time, state).
inline State equations_of_motion(const StageModel& stage, const EnvironmentSettings& environment, double stage_time_s,
                                 const State& state) {
  return state_derivative(environment, state, evaluate_forces(stage, environment, stage_time_s, state));
}

}  // namespace ascent
