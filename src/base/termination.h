// Why a flight or a solve ended. The flights (flight/) end with one, the solve (solve/) adds its
// own and reports it, the outputs and the exit status read it: so it sits below them all.
#pragma once

namespace ascent {

enum class Termination {
  ok,
  ground_impact,           // altitude below zero after lift-off
  no_lift_off,             // at rest on the ground with thrust not above weight (flight/lift_off.h)
  mass_exhausted,          // mass not positive during a flight
  non_finite_state,        // a state component became NaN or infinite
  equal_residuals,         // secant step with y == y_prev: the next iterate is undefined
  max_iterations,          // the secant method did not converge in max_iterations updates
  parameter_out_of_range,  // a trial drove a duration or a mass out of its range
  goal_missed,             // the step converged but the goal misses by more than goal_tolerance
  singular_jacobian,       // Newton's method: the goals do not depend independently on the values
  runaway_step,            // a secant step far beyond the guesses' scale (solve/secant.h): not flown
  integration_failed,      // dopri5: the step size fell to rounding before the tolerance was met;
                           // RK4 with events: a step could not land on a crossing (too many pieces)
  capability_not_bracketed,  // the capability bracket's lower payload misses the goal, or its upper one reaches it
  infeasible,              // an optimisation found no point that meets every constraint within its tolerance
  not_optimal,             // an optimisation stopped (its evaluation limit, the solver's failure) short of an optimum
  guidance_propellant,     // the last guided burn burned out before the time to go reached zero
  guidance_failed,         // closed-loop guidance did not converge, or its target plane is out of reach
};

// "ok", "ground_impact", ...: the stable machine-readable name written into summary.json.
const char* termination_name(Termination termination);

}  // namespace ascent
