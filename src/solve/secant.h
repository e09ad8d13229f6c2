// The listing's CNVG: the secant method started from two user-typed trial values.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "solve/summary.h"

namespace ascent {

struct SecantSettings {
  double first_guess = 0.0;
  double second_guess = 0.0;
  double tolerance = 2e-6;  // EPS: converged when |x_next - x| < EPS
  int max_iterations = 50;  // updates after the two guesses
};

enum class SecantStatus { converged, equal_residuals, max_iterations, trial_failed, runaway_step };

struct SecantResult {
  SecantStatus status = SecantStatus::converged;
  std::vector<Iterate> iterations;  // every trial flown, in order
  double runaway_next = std::nan("");  // with runaway_step: the iterate that was not flown
};

// The largest secant step taken: 100 times the scale of the guesses, the larger of their span and
// their magnitudes. The guesses say where the user expects the answer; a step a hundred times
// farther is an extrapolation of the secant line far outside where the goal was measured (a goal
// nearly flat in the value: y - y_prev tiny but not zero), and flying it would only give a
// nonsense trial (a tilt of radians per second, a coast of years). The report's runs step at most
// 0.73 times the guesses' span (run 3: -0.013 -> -0.0108 from guesses 0.003 apart), so no
// converging run comes near the bound and none of their iterates changes.
constexpr double kRunawayStepFactor = 100.0;

inline double secant_step_bound(const SecantSettings& settings) {
  return kRunawayStepFactor * std::max({std::fabs(settings.second_guess - settings.first_guess),
                                        std::fabs(settings.first_guess), std::fabs(settings.second_guess)});
}

// `trial(x, residual&)` flies x and returns false when the flight failed (the solve stops there).
// `on_trial(value, residual, next_value)` sees every trial once, with the secant iterate computed
// from it (the report's `XN EQ. ..., YO EQ. ...` line), NaN where none follows.
// Each update is CNVG's: DY = (YN - YO)/(XN - XO), DX = -YN/DY, XN = XN + DX, converged when
// |XO - XN| < EPS; the converged iterate is flown once more, and that flight is the answer.
// A step longer than secant_step_bound() (or not finite) is not flown: the solve stops with
// runaway_step, the rejected iterate in `runaway_next` and shown to on_trial as the next value.
template <class Trial, class OnTrial>
SecantResult secant_solve(const SecantSettings& settings, Trial&& trial, OnTrial&& on_trial) {
  const double none = std::nan("");
  const double step_bound = secant_step_bound(settings);
  SecantResult result;
  auto fly = [&](double x, double& y) {
    y = none;
    const bool ok = trial(x, y);
    result.iterations.push_back({x, y});
    if (!ok) on_trial(x, y, none);
    return ok;
  };
  auto finish = [&](SecantStatus status) {
    result.status = status;
    return result;
  };

  double x_old = settings.first_guess, y_old = none;
  if (!fly(x_old, y_old)) return finish(SecantStatus::trial_failed);
  on_trial(x_old, y_old, none);
  double x = settings.second_guess, y = none;
  if (!fly(x, y)) return finish(SecantStatus::trial_failed);
  for (int update = 0;; ++update) {
    if (update == settings.max_iterations || y == y_old) {
      on_trial(x, y, none);
      return finish(y == y_old ? SecantStatus::equal_residuals : SecantStatus::max_iterations);
    }
    const double slope = (y - y_old) / (x - x_old);
    const double x_next = x + (-y / slope);
    on_trial(x, y, x_next);
    if (!(std::fabs(x_next - x) <= step_bound)) {  // NaN too
      result.runaway_next = x_next;
      return finish(SecantStatus::runaway_step);
    }
    const bool converged = std::fabs(x - x_next) < settings.tolerance;
    x_old = x;
    y_old = y;
    x = x_next;
    if (!fly(x, y)) return finish(SecantStatus::trial_failed);
    if (converged) {
      on_trial(x, y, none);
      return finish(SecantStatus::converged);
    }
  }
}

}  // namespace ascent
