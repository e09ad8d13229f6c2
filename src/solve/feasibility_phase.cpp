#include "solve/feasibility_phase.h"

#include <algorithm>
#include <cmath>

#include "solve/small_linear.h"

namespace ascent {
namespace {

// The weighted residuals at a point and, with `jacobian`, their rows over the n variables: the
// equalities, then each violated inequality (an inequality met has no residual: it is not a
// target, only a wall).
struct Residuals {
  std::vector<double> r;
  std::vector<double> rows;  // row-major, r.size() x n
  double squares() const {
    double s = 0.0;
    for (double v : r) s += v * v;
    return 0.5 * s;
  }
};

Residuals residuals(const ScaledProblem& problem, const ScaledPoint& p, bool jacobian) {
  const std::size_t n = p.u.size();
  const std::vector<double> te = problem.equality_tolerances(), ti = problem.inequality_tolerances();
  Residuals out;
  auto add = [&](double value, double tolerance, const double* row) {
    out.r.push_back(value / tolerance);
    if (jacobian)
      for (std::size_t j = 0; j < n; ++j) out.rows.push_back(row[j] / tolerance);
  };
  for (std::size_t i = 0; i < p.equal.size(); ++i)
    add(p.equal[i], te[i], jacobian ? &problem.equal_jacobian()[i * n] : nullptr);
  for (std::size_t i = 0; i < p.inequal.size(); ++i)
    if (p.inequal[i] > 0.0) add(p.inequal[i], ti[i], jacobian ? &problem.inequal_jacobian()[i * n] : nullptr);
  return out;
}

}  // namespace

FeasibilityEnd find_feasible_point(ScaledProblem& problem, std::vector<double>& u, double inside) {
  FeasibilityEnd end;
  const std::size_t n = u.size();
  double lambda = -1.0;  // the Levenberg-Marquardt damping; set from the first Jacobian
  bool going = true;
  while (going) {
    Residuals here;
    double worst = 0.0;
    bool flew = false;
    going = problem.guarded([&] {
      const ScaledPoint& p = problem.at(u, true);
      flew = p.measure.flew();
      worst = p.worst_violation;
      if (flew) here = residuals(problem, p, true);
    });
    if (!going) break;
    if (!flew) {
      end.words = "the point reached does not fly";
      return end;
    }
    if (worst <= inside) {
      end.feasible = true;
      end.words = "every constraint within its tolerance";
      return end;
    }
    ++end.jacobians;
    const std::size_t m = here.r.size();
    // g = J^T r, the gradient of the squares. A variable at a bound that the descent would push
    // outward is held there: its column leaves the step (a projected step could otherwise stall).
    std::vector<double> g(n, 0.0);
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < n; ++j) g[j] += here.rows[i * n + j] * here.r[i];
    std::vector<bool> held(n, false);
    for (std::size_t j = 0; j < n; ++j) held[j] = (u[j] <= 0.0 && g[j] > 0.0) || (u[j] >= 1.0 && g[j] < 0.0);
    std::vector<double> a(m * n, 0.0);
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < n; ++j) a[i * n + j] = held[j] ? 0.0 : here.rows[i * n + j];
    // J J^T (m x m): the step delta = -J^T (J J^T + lambda I)^-1 r is the damped Gauss-Newton
    // step (J^T J + lambda I) delta = -J^T r in the form whose system has one row per residual.
    std::vector<double> normal(m * m, 0.0);
    double trace = 0.0;
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t k = 0; k < m; ++k) {
        double s = 0.0;
        for (std::size_t j = 0; j < n; ++j) s += a[i * n + j] * a[k * n + j];
        normal[i * m + k] = s;
        if (i == k) trace += s;
      }
    if (!(trace > 0.0)) {
      end.words = "the constraints do not depend on the variables free to move";
      return end;
    }
    if (lambda < 0.0) lambda = 1e-6 * trace / static_cast<double>(m);
    const double before = here.squares();
    bool accepted = false;
    for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
      std::vector<double> damped = normal;
      for (std::size_t i = 0; i < m; ++i) damped[i * m + i] += lambda;
      const std::optional<std::vector<double>> y = solve_dense(damped, here.r);
      if (!y) {
        lambda *= 10.0;
        continue;
      }
      std::vector<double> trial(n);
      for (std::size_t j = 0; j < n; ++j) {
        double d = 0.0;
        for (std::size_t i = 0; i < m; ++i) d -= a[i * n + j] * (*y)[i];
        trial[j] = std::clamp(u[j] + d, 0.0, 1.0);
      }
      double after = 0.0;
      bool trial_flew = false;
      going = problem.guarded([&] {
        const ScaledPoint& p = problem.at(trial, false);
        trial_flew = p.measure.flew();
        if (trial_flew) after = residuals(problem, p, false).squares();
      });
      if (!going) break;
      if (trial_flew && after < before) {
        u = trial;
        accepted = true;
        lambda = std::max(lambda / 10.0, 1e-12 * trace);
      } else {
        lambda *= 10.0;
      }
    }
    if (!going) break;
    if (!accepted) {
      end.words = "no step reduces the violations (a local minimum of their squares)";
      return end;
    }
  }
  end.words = "stopped";
  return end;
}

}  // namespace ascent
