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

// Half the sum of the squared scaled violations, and its gradient J^T c; stops once feasible.
double squares(unsigned n, const double* u, double* gradient, void* data) {
  Context& c = *static_cast<Context*>(data);
  double value = c.problem.failed_squares();
  guarded(c, [&] {
    const ScaledPoint& p = c.problem.at(std::vector<double>(u, u + n), gradient != nullptr);
    if (gradient) std::fill(gradient, gradient + n, 0.0);
    if (!p.measure.flew()) return;
    value = 0.0;
    auto add = [&](double violation, const double* row) {
      value += 0.5 * violation * violation;
      if (gradient)
        for (unsigned j = 0; j < n; ++j) gradient[j] += violation * row[j];
    };
    for (std::size_t i = 0; i < p.equal.size(); ++i) add(p.equal[i], &c.problem.equal_jacobian()[i * n]);
    for (std::size_t i = 0; i < p.inequal.size(); ++i)
      if (p.inequal[i] > 0.0) add(p.inequal[i], &c.problem.inequal_jacobian()[i * n]);
    c.problem.saw_squares(value);
    if (p.feasible()) nlopt_force_stop(c.opt);  // the optimisation proper starts here
  });
  return value;
}

nlopt_result solve(Context& c, std::vector<double>& u, nlopt_func f, double tolerance, bool with_constraints) {
  const unsigned n = static_cast<unsigned>(u.size());
  c.opt = nlopt_create(NLOPT_LD_SLSQP, n);
  const std::vector<double> lower(n, 0.0), upper(n, 1.0);
  nlopt_set_lower_bounds(c.opt, lower.data());
  nlopt_set_upper_bounds(c.opt, upper.data());
  nlopt_set_min_objective(c.opt, f, &c);
  // A constraint NLopt refuses (more equalities than variables) would otherwise be dropped
  // silently, and the solver run without it.
  nlopt_result added = NLOPT_SUCCESS;
  if (with_constraints && c.problem.equalities() > 0) {
    const std::vector<double> tol = c.problem.equality_tolerances();
    added = nlopt_add_equality_mconstraint(c.opt, static_cast<unsigned>(tol.size()), equalities, &c, tol.data());
  }
  if (added >= 0 && with_constraints && c.problem.inequalities() > 0) {
    const std::vector<double> tol = c.problem.inequality_tolerances();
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
  if (!problem.last().feasible() && problem.equalities() + problem.inequalities() > 0) {
    solve(c, u, squares, 1e-14, false);
    if (problem.stopped()) return {false, "stopped"};
    if (problem.best_feasible()) u = problem.best_feasible()->u;  // the first feasible point
  }
  const auto converged = [](nlopt_result code) {
    return code == NLOPT_SUCCESS || code == NLOPT_FTOL_REACHED || code == NLOPT_XTOL_REACHED;
  };
  nlopt_result code = solve(c, u, objective, tolerance, true);
  // ROUNDOFF_LIMITED is NLopt's word both for the finite differences' noise ending the progress
  // at an optimum and for a singular least-squares subproblem anywhere. Restarted once from where
  // it stopped (a fresh quasi-Newton matrix), an optimum stays put: converged if the restart
  // converges or moves the objective by no more than `tolerance`.
  const auto objective_at = [&](double& value) { return problem.guarded([&] { value = problem.at(u, false).objective; }); };
  double before = 0.0, after = 0.0;
  if (code == NLOPT_ROUNDOFF_LIMITED && objective_at(before)) {
    code = solve(c, u, objective, tolerance, true);
    if (code == NLOPT_ROUNDOFF_LIMITED && objective_at(after) && std::fabs(after - before) <= tolerance * std::fabs(before)) {
      return {true, "ROUNDOFF_LIMITED twice at the same objective"};
    }
  }
  return {converged(code) && !problem.stopped(), nlopt_result_to_string(code)};
}

}  // namespace ascent
