// Optimal ascent: the `optimize` block solved by a nonlinear-programming solver (NLopt's SLSQP),
// over the mission's own flights. The solver sees a scaled problem: each variable mapped onto
// [0, 1] by its bounds, the objective divided by its size at the start, each constraint by a
// scale of its kind (the Earth's radius for a length, the circular speed at the surface for a
// speed, 1 rad for an angle, the launch mass for a mass, the limit itself for a flight limit), so
// that nothing depends on the units a mission is written in. Gradients are finite differences:
// central, or one-sided of second order at a bound, with a step per variable of the cube root of
// the flight's noise (the integrator's tolerance) times its range.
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
