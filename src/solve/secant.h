// The listing's CNVG: the secant method started from two user-typed trial values, made robust
// where the listing never checked: a trial that fails after a good one is stepped back from, and a
// small step whose goal still misses is not taken for convergence.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "solve/summary.h"

namespace ascent {

struct SecantSettings {
  double first_guess = 0.0;
  double second_guess = 0.0;
  double tolerance = 2e-6;  // EPS: converged when |x_next - x| < EPS
  int max_iterations = 50;  // updates after the two guesses
  // The goal must hold this well, |y| <= goal_tolerance, for a step below EPS to end the solve.
  double goal_tolerance = std::numeric_limits<double>::infinity();
};

enum class SecantStatus { converged, equal_residuals, max_iterations, trial_failed, runaway_step, goal_missed };

struct SecantResult {
  SecantStatus status = SecantStatus::converged;
  std::vector<Iterate> iterations;  // every trial flown, in order, failed ones included (NaN residual)
  double runaway_next = std::nan("");  // with runaway_step: the iterate that was not flown
  int step_backs = 0;                  // trials flown halfway back toward the best trial after a failure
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

// After a failed trial the step from the best trial is halved at most this many times (to 1/1024
// of the step that failed) before the solve gives up: a region of failing flights that close to
// the best trial is not a step too long but where the goal lies beyond what the vehicle can fly.
constexpr int kSecantStepBacks = 10;

// A step below EPS with the goal still missed has stalled when it did not at least halve the miss:
// near a simple root the secant method converges superlinearly (order 1.618), so each small step
// cuts the miss far below half; one that does not sits at a kink, a jump or the edge of flyable
// values, where more steps only creep, and the goal is out of reach from here.
constexpr double kSecantStallRatio = 0.5;

// `trial(x, residual&)` flies x and returns false when the flight failed.
// `on_trial(value, residual, next_value)` sees every trial once, with the iterate flown next (the
// report's `XN EQ. ..., YO EQ. ...` line; after a failed trial, the step back), NaN where none
// follows.
// Each update is CNVG's: DY = (YN - YO)/(XN - XO), DX = -YN/DY, XN = XN + DX, converged when
// |XO - XN| < EPS and |YN| <= goal_tolerance; the converged iterate is flown once more, and that
// flight is the answer. The normal path is the listing's arithmetic exactly; the rest only adds
// trials where the listing would have stopped or reported a wrong convergence:
// - the first guess failing ends the solve (trial_failed): there is nothing to step back toward;
// - a later trial failing is followed by one halfway between the best trial so far (the smallest
//   |y|) and it, up to kSecantStepBacks times; the first good one becomes the newest iterate with
//   the best trial as the one before it, and the update goes on from that pair;
// - a step below EPS with |y| > goal_tolerance goes on iterating, and stops with goal_missed only
//   when it stalled (kSecantStallRatio).
// A step longer than secant_step_bound() (or not finite) is not flown: the solve stops with
// runaway_step, the rejected iterate in `runaway_next` and shown to on_trial as the next value.
template <class Trial, class OnTrial>
SecantResult secant_solve(const SecantSettings& settings, Trial&& trial, OnTrial&& on_trial) {
  const double none = std::nan("");
  const double step_bound = secant_step_bound(settings);
  SecantResult result;
  Iterate best{none, none};
  auto fly = [&](double x, double& y) {
    y = none;
    const bool ok = trial(x, y);
    result.iterations.push_back({x, y});
    if (ok && std::isfinite(y) && !(std::fabs(y) >= std::fabs(best.residual))) best = {x, y};  // the first too
    return ok;
  };
  auto finish = [&](SecantStatus status) {
    result.status = status;
    return result;
  };
  // After `x` failed: halves the step from the best trial until a trial flies; false when none did.
  auto step_back = [&](double& x, double& y) {
    for (int k = 0; k < kSecantStepBacks; ++k) {
      const double back = best.value + (x - best.value) / 2.0;
      on_trial(x, none, back);
      x = back;
      ++result.step_backs;
      if (fly(x, y)) return true;
    }
    on_trial(x, none, none);
    return false;
  };

  double x_old = settings.first_guess, y_old = none;
  if (!fly(x_old, y_old)) {
    on_trial(x_old, y_old, none);
    return finish(SecantStatus::trial_failed);
  }
  on_trial(x_old, y_old, none);
  double x = settings.second_guess, y = none;
  // The first guess is the only good trial, so the step back pairs with it.
  if (!fly(x, y) && !step_back(x, y)) return finish(SecantStatus::trial_failed);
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
    const bool small_step = std::fabs(x - x_next) < settings.tolerance;
    const Iterate before = best;
    x_old = x;
    y_old = y;
    x = x_next;
    if (!fly(x, y)) {
      if (!step_back(x, y)) return finish(SecantStatus::trial_failed);
      // The pair goes on from the anchor the step back was taken from (the best trial before
      // the failure), so the next secant line spans the two good trials nearest the goal.
      x_old = before.value;
      y_old = before.residual;
      continue;
    }
    if (!small_step) continue;
    if (std::fabs(y) <= settings.goal_tolerance) {
      on_trial(x, y, none);
      return finish(SecantStatus::converged);
    }
    if (!(std::fabs(y) < kSecantStallRatio * std::fabs(y_old))) {
      on_trial(x, y, none);
      return finish(SecantStatus::goal_missed);
    }
  }
}

}  // namespace ascent
