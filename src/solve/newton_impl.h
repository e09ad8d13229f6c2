// The template body of newton_solve; included by newton.h only.
#pragma once

#include <algorithm>
#include <cmath>

namespace ascent {
namespace newton_detail {

inline double scaled_norm(const std::vector<double>& residuals, const std::vector<double>& scale) {
  double sum = 0.0;
  for (std::size_t i = 0; i < residuals.size(); ++i) sum += (residuals[i] / scale[i]) * (residuals[i] / scale[i]);
  return std::sqrt(sum);
}

}  // namespace newton_detail

template <class Trial>
NewtonResult newton_solve(const NewtonSettings& settings, Trial&& trial) {
  using newton_detail::scaled_norm;
  const std::size_t n = settings.start.size();
  NewtonResult result;
  auto fly = [&](const std::vector<double>& x, std::vector<double>& f) {
    ++result.trials;
    f.assign(n, 0.0);
    return trial(x, f);
  };

  std::vector<double> x = settings.start, f;
  if (!fly(x, f)) {
    result.iterations.push_back({x, {}});
    result.status = NewtonStatus::trial_failed;
    return result;
  }
  result.iterations.push_back({x, f});

  for (int update = 0; update < settings.max_iterations; ++update) {
    // Forward differences: a step of sqrt(machine epsilon) relative to the value, floored at the
    // variable's own tolerance so a zero start still moves.
    std::vector<std::vector<double>> jacobian(n, std::vector<double>(n, 0.0));
    for (std::size_t j = 0; j < n; ++j) {
      const double h = std::max(1.5e-8 * std::fabs(x[j]), settings.tolerance[j]);
      std::vector<double> xh = x, fh;
      xh[j] += h;
      if (!fly(xh, fh)) {
        result.iterations.push_back({xh, {}});
        result.status = NewtonStatus::trial_failed;
        return result;
      }
      for (std::size_t i = 0; i < n; ++i) jacobian[i][j] = (fh[i] - f[i]) / h;
    }
    std::vector<double> minus_f(n), step;
    for (std::size_t i = 0; i < n; ++i) minus_f[i] = -f[i];
    if (!solve_linear_system(jacobian, minus_f, step)) {
      result.status = NewtonStatus::singular_jacobian;
      return result;
    }

    // Backtracking: halve the step until the scaled residual decreases (at most 10 halvings; the
    // last candidate is taken regardless, so a flat residual cannot stall the iteration). A
    // candidate whose trial fails (a value out of its range, a flight that crashes) says only that
    // the step went too far, as a nearly singular Jacobian's first step often does: those are
    // halved on, up to 40 times (1e-12 of the Newton step), before the solve stops.
    constexpr int kHalvings = 10, kFailedHalvings = 40;
    const double norm = scaled_norm(f, settings.goal_scale);
    double lambda = 1.0;
    std::vector<double> x_next(n), f_next;
    for (int halving = 0;; ++halving) {
      for (std::size_t j = 0; j < n; ++j) x_next[j] = x[j] + lambda * step[j];
      const bool ok = fly(x_next, f_next);
      if (!ok && halving == kFailedHalvings) {
        result.iterations.push_back({x_next, {}});
        result.status = NewtonStatus::trial_failed;
        return result;
      }
      if (ok && (scaled_norm(f_next, settings.goal_scale) < norm || halving >= kHalvings)) break;
      lambda /= 2.0;
    }
    bool converged = true;
    for (std::size_t j = 0; j < n; ++j) converged = converged && std::fabs(x_next[j] - x[j]) < settings.tolerance[j];
    x = x_next;
    f = f_next;
    result.iterations.push_back({x, f});
    if (converged) {
      result.status = NewtonStatus::converged;
      return result;
    }
  }
  result.status = NewtonStatus::max_iterations;
  return result;
}

}  // namespace ascent
