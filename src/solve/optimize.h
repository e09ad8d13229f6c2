// Optimal ascent: the `optimize` block solved by a nonlinear-programming solver from Debian
// (NLopt's SLSQP by default, or IPOPT: solve/nlp_solvers.h) on the scaled problem of
// solve/scaled_problem.h, whose every point is one of the mission's own flights.
#pragma once

#include "settings/mission_settings.h"
#include "solve/solve_mission.h"
#include "solve/summary.h"

namespace ascent {

// `mission` has an optimize block (and no targets). The Summary is the final flight at the point
// reported, with `optimization` filled: the optimum (ok), or, when none was found, the least
// infeasible point (Termination::infeasible) or the best feasible one (Termination::not_optimal),
// with the reason.
Summary solve_optimization(const MissionSettings& mission, const SolveObservers& observers);

}  // namespace ascent
