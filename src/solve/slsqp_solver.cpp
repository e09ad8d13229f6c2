// NLopt's SLSQP on the scaled problem (solve/nlp_solvers.h).
#include <algorithm>
#include <cmath>

#include <nlopt.h>

#include "solve/nlp_solvers.h"

namespace ascent {
namespace {

struct Context {
  ScaledProblem& problem;
  nlopt_opt opt = nullptr;
};

// A callback's body, or the solver stopped when it must stop.
template <class F>
void guarded(Context& c, F&& body) {
  if (!c.problem.guarded(body)) nlopt_force_stop(c.opt);
}

double objective(unsigned n, const double* u, double* gradient, void* data) {
  Context& c = *static_cast<Context*>(data);
  double value = 1e300;
  guarded(c, [&] {
    const ScaledPoint& p = c.problem.at(std::vector<double>(u, u + n), gradient != nullptr);
    value = p.objective;
    if (gradient) std::copy(c.problem.objective_gradient().begin(), c.problem.objective_gradient().end(), gradient);
  });
  return value;
}

void equalities(unsigned m, double* result, unsigned n, const double* u, double* gradient, void* data) {
  Context& c = *static_cast<Context*>(data);
  std::fill(result, result + m, 1e300);
  guarded(c, [&] {
    const ScaledPoint& p = c.problem.at(std::vector<double>(u, u + n), gradient != nullptr);
    std::copy(p.equal.begin(), p.equal.end(), result);
    if (gradient) std::copy(c.problem.equal_jacobian().begin(), c.problem.equal_jacobian().end(), gradient);
  });
}

void inequalities(unsigned m, double* result, unsigned n, const double* u, double* gradient, void* data) {
  Context& c = *static_cast<Context*>(data);
  std::fill(result, result + m, 1e300);
  guarded(c, [&] {
    const ScaledPoint& p = c.problem.at(std::vector<double>(u, u + n), gradient != nullptr);
    std::copy(p.inequal.begin(), p.inequal.end(), result);
    if (gradient) std::copy(c.problem.inequal_jacobian().begin(), c.problem.inequal_jacobian().end(), gradient);
  });
}

// The constraints' tolerances as NLopt is handed them: the user's, scaled, times kSolverTolerance. NLopt
// keeps the best point within the tolerances it is given; handed the user's own, that point spent
// their slack (residuals at 47-99 % of them) and its objective with it. The point reported is the
// last iterate (ScaledProblem::last_iterate()), which SLSQP's quadratic convergence brings far
// inside these.
std::vector<double> internal(std::vector<double> tolerances) {
  for (double& t : tolerances) t *= kSolverTolerance;
  return tolerances;
}

nlopt_result solve(Context& c, std::vector<double>& u, double tolerance) {
  const unsigned n = static_cast<unsigned>(u.size());
  c.opt = nlopt_create(NLOPT_LD_SLSQP, n);
  const std::vector<double> lower(n, 0.0), upper(n, 1.0);
  nlopt_set_lower_bounds(c.opt, lower.data());
  nlopt_set_upper_bounds(c.opt, upper.data());
  nlopt_set_min_objective(c.opt, objective, &c);
  // A constraint NLopt refuses (more equalities than variables) would otherwise be dropped
  // silently, and the solver run without it.
  nlopt_result added = NLOPT_SUCCESS;
  if (c.problem.equalities() > 0) {
    const std::vector<double> tol = internal(c.problem.equality_tolerances());
    added = nlopt_add_equality_mconstraint(c.opt, static_cast<unsigned>(tol.size()), equalities, &c, tol.data());
  }
  if (added >= 0 && c.problem.inequalities() > 0) {
    const std::vector<double> tol = internal(c.problem.inequality_tolerances());
    added = nlopt_add_inequality_mconstraint(c.opt, static_cast<unsigned>(tol.size()), inequalities, &c, tol.data());
  }
  if (added < 0) {
    nlopt_destroy(c.opt);
    c.opt = nullptr;
    return added;
  }
  nlopt_set_ftol_rel(c.opt, tolerance);
  double minimum = 0.0;
  const nlopt_result code = nlopt_optimize(c.opt, u.data(), &minimum);
  nlopt_destroy(c.opt);
  c.opt = nullptr;
  return code;
}

}  // namespace

SolverEnd run_slsqp(ScaledProblem& problem, std::vector<double>& u, double tolerance) {
  Context c{problem};
  const auto converged = [](nlopt_result code) {
    return code == NLOPT_SUCCESS || code == NLOPT_FTOL_REACHED || code == NLOPT_XTOL_REACHED;
  };
  nlopt_result code = solve(c, u, tolerance);
  // ROUNDOFF_LIMITED is NLopt's word both for the finite differences' noise ending the progress
  // at an optimum and for a singular least-squares subproblem anywhere. Restarted once from the
  // last iterate (a fresh quasi-Newton matrix), an optimum stays put: converged if the restart
  // converges or ends at an iterate whose objective moved by no more than `tolerance`.
  if (code == NLOPT_ROUNDOFF_LIMITED && problem.last_iterate() && !problem.stopped()) {
    const double before = problem.last_iterate()->objective;
    u = problem.last_iterate()->u;
    code = solve(c, u, tolerance);
    if (code == NLOPT_ROUNDOFF_LIMITED && !problem.stopped() &&
        roundoff_at_optimum(before, problem.last_iterate()->objective, tolerance)) {
      return {true, "ROUNDOFF_LIMITED twice at the same objective"};
    }
  }
  return {converged(code) && !problem.stopped(), nlopt_result_to_string(code)};
}

}  // namespace ascent
