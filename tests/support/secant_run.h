// One secant solve (solve/secant.h) with everything it showed its log: the numeric tests of the
// secant method read both the result and what on_trial saw, trial by trial.
#pragma once

#include <limits>
#include <vector>

#include "solve/secant.h"

namespace ascent::testing {

struct Seen {
  double value, residual, next;
};

struct SolveRun {
  SecantResult result;
  std::vector<Seen> seen;
};

inline SecantSettings secant_settings(double first_guess, double second_guess, double tolerance, int max_iterations,
                                      double goal_tolerance = std::numeric_limits<double>::infinity()) {
  SecantSettings s;
  s.first_guess = first_guess;
  s.second_guess = second_guess;
  s.tolerance = tolerance;
  s.max_iterations = max_iterations;
  s.goal_tolerance = goal_tolerance;
  return s;
}

template <class F>
SolveRun solve(const SecantSettings& settings, F&& f) {
  SolveRun run;
  run.result = secant_solve(
      settings, [&](double x, double& y) { return f(x, y); },
      [&](double x, double y, double next) { run.seen.push_back({x, y, next}); });
  return run;
}

}  // namespace ascent::testing
