// The nonlinear-programming solvers an optimisation may run on its scaled problem
// (solve/scaled_problem.h), both from Debian: NLopt's SLSQP (sequential quadratic programming, the
// default) and IPOPT 3.11 (an interior-point method with a limited-memory Hessian). Each starts
// at `u` and leaves it at its last point; neither lets an exception cross its C frames (the
// problem holds one, and the caller rethrows it).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "solve/scaled_problem.h"

namespace ascent {

// The solvers' constraint tolerances, as a fraction of the user's: well inside them, so that the
// point reported (the last iterate) meets each constraint to about a thousandth of its
// tolerance rather than on its edge.
constexpr double kSolverTolerance = 1e-3;

struct SolverEnd {
  bool converged = false;  // the solver's own test of optimality was met
  std::string words;       // the solver's status, as its documentation names it
};

// Whether SLSQP's second ROUNDOFF_LIMITED (after a restart from the last iterate, with a fresh
// quasi-Newton matrix) is an optimum: the restart moved the objective by at most `tolerance`
// relative to it. ROUNDOFF_LIMITED is NLopt's word both for the finite differences' noise ending
// the progress at an optimum and for a singular subproblem anywhere; only the first stays put.
inline bool roundoff_at_optimum(double objective_before, double objective_after, double tolerance) {
  return std::fabs(objective_after - objective_before) <= tolerance * std::fabs(objective_before);
}

// SLSQP from `u`, which the feasibility phase (solve/feasibility_phase.h) has made feasible where
// it could. `tolerance` is relative on the objective.
SolverEnd run_slsqp(ScaledProblem& problem, std::vector<double>& u, double tolerance);

// IPOPT from the same start, each constraint in units of its tolerance; `tolerance` is relative on
// the objective (the run settles when three feasible iterates keep it).
SolverEnd run_ipopt(ScaledProblem& problem, std::vector<double>& u, double tolerance);

}  // namespace ascent
