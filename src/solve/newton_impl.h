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

inline bool goals_met(const std::vector<double>& residuals, const std::vector<double>& scale) {
  for (std::size_t i = 0; i < residuals.size(); ++i)
    if (!(std::fabs(residuals[i]) <= scale[i])) return false;
  return true;
}

// Backtracking: halve the step until the scaled residual decreases (at most kHalvings; the last
// candidate is taken regardless, so a flat residual cannot stall the iteration). A candidate whose
// trial fails (a value out of its range, a flight that crashes) says only that the step went too
// far, as a nearly singular Jacobian's first step often does: those are halved on, up to
// kFailedHalvings times (1e-12 of the Newton step), before the solve stops.
constexpr int kHalvings = 10, kFailedHalvings = 40;

// A step that does not halve the scaled residual is not Newton's quadratic convergence: the
// Broyden Jacobian has drifted (or the finite differences' one was poor), so the next is rebuilt.
constexpr double kProgressRatio = 0.5;

}  // namespace newton_detail

template <class Trial>
NewtonResult newton_solve(const NewtonSettings& settings, Trial&& trial) {
  using namespace newton_detail;
  const std::size_t n = settings.start.size();
  NewtonResult result;
  auto fly = [&](const std::vector<double>& x, std::vector<double>& f) {
    ++result.trials;
    f.assign(n, 0.0);
    if (trial(x, f)) return true;
    result.iterations.push_back({x, {}, result.trials});
    return false;
  };
  auto finish = [&](NewtonStatus status) {
    result.status = status;
    return result;
  };
  std::vector<std::vector<double>> jacobian(n, std::vector<double>(n, 0.0));
  // Forward differences: a step of sqrt(machine epsilon) relative to the value, floored at the
  // variable's own tolerance so a zero start still moves. A coarse tolerance (as large as the
  // value) makes that floor a poor derivative, so before a stall is believed the Jacobian is
  // rebuilt `fine`, the floor at sqrt(machine epsilon) of the tolerance.
  bool fine = false;
  auto difference_jacobian = [&](const std::vector<double>& x, const std::vector<double>& f) {
    ++result.difference_jacobians;
    for (std::size_t j = 0; j < n; ++j) {
      const double floor = fine ? 1.5e-8 * settings.tolerance[j] : settings.tolerance[j];
      const double h = std::max(1.5e-8 * std::fabs(x[j]), floor);
      std::vector<double> xh = x, fh;
      xh[j] += h;
      if (!fly(xh, fh)) return false;
      for (std::size_t i = 0; i < n; ++i) jacobian[i][j] = (fh[i] - f[i]) / h;
    }
    return true;
  };

  std::vector<double> x = settings.start, f;
  if (!fly(x, f)) return finish(NewtonStatus::trial_failed);
  result.iterations.push_back({x, f, result.trials});
  if (!difference_jacobian(x, f)) return finish(NewtonStatus::trial_failed);
  bool fresh = true;  // the Jacobian was built by differences at x (not updated by Broyden)

  for (int update = 0; update < settings.max_iterations;) {
    std::vector<double> minus_f(n), step;
    for (std::size_t i = 0; i < n; ++i) minus_f[i] = -f[i];
    if (!solve_linear_system(jacobian, minus_f, step)) {
      if (fresh) return finish(NewtonStatus::singular_jacobian);
      if (!difference_jacobian(x, f)) return finish(NewtonStatus::trial_failed);
      fresh = true;
      continue;
    }
    const double norm = scaled_norm(f, settings.goal_scale);
    double lambda = 1.0;
    bool rebuild = false;
    std::vector<double> x_next(n), f_next;
    for (int halving = 0;; ++halving) {
      for (std::size_t j = 0; j < n; ++j) x_next[j] = x[j] + lambda * step[j];
      const bool ok = fly(x_next, f_next);
      if (!ok && halving == kFailedHalvings) return finish(NewtonStatus::trial_failed);
      const bool better = ok && scaled_norm(f_next, settings.goal_scale) < norm;
      // A Broyden Jacobian whose full step does not improve is not worth searching along: the
      // differences' one is rebuilt at x and the update begins again.
      if (!fresh && !better) {
        rebuild = true;
        break;
      }
      if (better || (ok && halving >= kHalvings)) break;
      lambda /= 2.0;
    }
    if (rebuild) {
      if (!difference_jacobian(x, f)) return finish(NewtonStatus::trial_failed);
      fresh = true;
      continue;
    }
    ++update;
    const double norm_next = scaled_norm(f_next, settings.goal_scale);
    bool small = true;
    std::vector<double> dx(n), df(n);
    for (std::size_t j = 0; j < n; ++j) {
      dx[j] = x_next[j] - x[j];
      small = small && std::fabs(dx[j]) < settings.tolerance[j];
    }
    for (std::size_t i = 0; i < n; ++i) df[i] = f_next[i] - f[i];
    const bool progress = norm_next < kProgressRatio * norm;
    const bool was_fresh = fresh;
    x = x_next;
    f = f_next;
    result.iterations.push_back({x, f, result.trials});
    if (small && goals_met(f, settings.goal_scale)) return finish(NewtonStatus::converged);
    // A small step from the fine differences' Jacobian that did not halve the miss: stalled where
    // the residual is smallest, not at a root. From a Broyden Jacobian, or a coarse one, it may
    // only have been a poor derivative.
    if (small && was_fresh && !progress) {
      if (fine) return finish(NewtonStatus::goal_missed);
      fine = true;
    }
    if (small || !progress) {
      if (!difference_jacobian(x, f)) return finish(NewtonStatus::trial_failed);
      fresh = true;
    } else {
      broyden_update(jacobian, dx, df, settings.tolerance);
      ++result.broyden_updates;
      fresh = false;
    }
  }
  return finish(NewtonStatus::max_iterations);
}

}  // namespace ascent
