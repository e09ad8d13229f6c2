// The nonlinear-programming solvers an optimisation may run on its scaled problem
// (solve/scaled_problem.h), both from Debian: NLopt's SLSQP (sequential quadratic programming, the
// default) and IPOPT 3.11 (an interior-point method with a limited-memory Hessian). Each starts
// at `u` and leaves it at its last point; neither lets an exception cross its C frames (the
// problem holds one, and the caller rethrows it).
#pragma once

#include <string>
#include <vector>

#include "solve/scaled_problem.h"

namespace ascent {

struct SolverEnd {
  bool converged = false;  // the solver's own test of optimality was met
  std::string words;       // the solver's status, as its documentation names it
};

// SLSQP. From an infeasible start it first minimises the constraints' least squares (bounds
// alone) until a point is feasible: from a user's guess far outside the constraints, SLSQP's
// linearised constraints are otherwise inconsistent and it stalls, while the squares always have a
// descent direction. `tolerance` is relative on the objective.
SolverEnd run_slsqp(ScaledProblem& problem, std::vector<double>& u, double tolerance);

// IPOPT, which has its own restoration phase; `tolerance` is its convergence tolerance `tol`.
SolverEnd run_ipopt(ScaledProblem& problem, std::vector<double>& u, double tolerance);

}  // namespace ascent
