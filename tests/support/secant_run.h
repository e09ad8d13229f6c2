// One secant solve (solve/secant.h) with everything it showed its log: the numeric tests of the
// secant method read both the result and what on_trial saw, trial by trial.
#pragma once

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

template <class F>
SolveRun solve(const SecantSettings& settings, F&& f) {
  SolveRun run;
  run.result = secant_solve(
      settings, [&](double x, double& y) { return f(x, y); },
      [&](double x, double y, double next) { run.seen.push_back({x, y, next}); });
  return run;
}

}  // namespace ascent::testing
