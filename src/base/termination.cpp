#include "base/termination.h"

namespace ascent {

const char* termination_name(Termination termination) {
  switch (termination) {
    case Termination::ok: return "ok";
    case Termination::ground_impact: return "ground_impact";
    case Termination::no_lift_off: return "no_lift_off";
    case Termination::mass_exhausted: return "mass_exhausted";
    case Termination::non_finite_state: return "non_finite_state";
    case Termination::equal_residuals: return "equal_residuals";
    case Termination::max_iterations: return "max_iterations";
    case Termination::parameter_out_of_range: return "parameter_out_of_range";
    case Termination::goal_missed: return "goal_missed";
    case Termination::singular_jacobian: return "singular_jacobian";
    case Termination::runaway_step: return "runaway_step";
    case Termination::integration_failed: return "integration_failed";
    case Termination::capability_not_bracketed: return "capability_not_bracketed";
    case Termination::infeasible: return "infeasible";
    case Termination::not_optimal: return "not_optimal";
    case Termination::guidance_propellant: return "guidance_propellant";
    case Termination::guidance_failed: return "guidance_failed";
  }
  return "unknown";
}

}  // namespace ascent
