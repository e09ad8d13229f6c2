#include "solve/optimality.h"

#include <algorithm>
#include <cmath>

#include "solve/small_linear.h"

namespace ascent {
namespace {

// A variable this close to a bound in [0, 1] sits on it (the summary's at_bound uses the same).
constexpr double kAtBound = 1e-9;

struct Active {
  bool equality = false;
  std::size_t k = 0;  // into the problem's equalities or inequalities
};

}  // namespace

Optimality optimality_at(const ScaledProblem& problem, const ScaledPoint& at, const OptimizeSettings& settings) {
  const std::size_t n = at.u.size();
  const std::vector<double>& g = problem.objective_gradient();
  const std::vector<double> inequal_tolerance = problem.inequality_tolerances();
  // The active set: every equality; an inequality within its tolerance of its boundary (or
  // beyond it).
  std::vector<Active> active;
  for (std::size_t k = 0; k < problem.equalities(); ++k) active.push_back({true, k});
  for (std::size_t k = 0; k < problem.inequalities(); ++k)
    if (at.inequal[k] >= -inequal_tolerance[k]) active.push_back({false, k});
  auto row = [&](const Active& a) {
    return a.equality ? &problem.equal_jacobian()[a.k * n] : &problem.inequal_jacobian()[a.k * n];
  };
  std::vector<bool> bound(n);
  for (std::size_t j = 0; j < n; ++j) bound[j] = at.u[j] <= kAtBound || at.u[j] >= 1.0 - kAtBound;

  // y over the free variables; an inequality whose multiplier comes out negative pulls the point
  // into the constraint rather than holding it back: it is not active, and leaves the set.
  std::vector<double> y;
  for (;;) {
    const std::size_t m = active.size();
    std::vector<double> a(m * n, 0.0), free_g(n, 0.0);
    for (std::size_t j = 0; j < n; ++j) free_g[j] = bound[j] ? 0.0 : g[j];
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < n; ++j) a[i * n + j] = bound[j] ? 0.0 : row(active[i])[j];
    y = least_squares_multipliers(a, m, n, free_g);
    std::size_t wrong = m;
    for (std::size_t i = 0; i < m; ++i)
      if (!active[i].equality && y[i] < 0.0 && (wrong == m || y[i] < y[wrong])) wrong = i;
    if (wrong == m) break;
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(wrong));
  }

  // The Lagrangian's gradient r = g + J^T y: the residual over the free variables, and at a bound
  // a component that would move the variable inward (r < 0 at the lower bound of a minimisation).
  std::vector<double> r = g;
  for (std::size_t i = 0; i < active.size(); ++i)
    for (std::size_t j = 0; j < n; ++j) r[j] += y[i] * row(active[i])[j];
  Optimality out;
  out.constraint_multipliers.assign(settings.constraints.size(), 0.0);
  out.variable_multipliers.assign(n, std::nullopt);
  const double to_objective = problem.objective_sign() * problem.objective_scale();  // d F = this * d f
  for (std::size_t j = 0; j < n; ++j) {
    const bool lower = at.u[j] <= kAtBound;
    const bool inward = bound[j] && (lower ? r[j] < 0.0 : r[j] > 0.0);
    if (!bound[j] || inward) out.kkt_residual = std::max(out.kkt_residual, std::fabs(r[j]));
    // d f / d(bound), through u = (x - min) / (max - min): moving either bound by dx moves the
    // variable with it, and f by r dx / (max - min).
    if (bound[j]) {
      const OptimizeVariable& v = settings.vary[j];
      out.variable_multipliers[j] = inward ? 0.0 : to_objective * r[j] / (v.max - v.min);
    }
  }
  // A scaled constraint is (goal - target) / scale for an equality and a max, (min - goal) /
  // scale for a min: d f*/d target = -y / scale, d f*/d max = -y / scale, d f*/d min = +y / scale.
  for (std::size_t i = 0; i < active.size(); ++i) {
    const ScaledProblem::Constraint& c =
        active[i].equality ? problem.equality_constraints()[active[i].k] : problem.inequality_constraints()[active[i].k];
    const double side = c.side == ScaledProblem::Constraint::Side::above_min ? 1.0 : -1.0;
    out.constraint_multipliers[c.index] = to_objective * side * y[i] / problem.constraint_scale(c.index);
  }
  return out;
}

}  // namespace ascent
