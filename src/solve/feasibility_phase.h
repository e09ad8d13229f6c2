// The feasibility phase of an optimisation: from the user's start to a point that meets every
// constraint, before either solver (solve/nlp_solvers.h) starts. Levenberg-Marquardt (Nocedal &
// Wright, Numerical Optimization, 2nd ed., section 10.3) on the violations measured in their
// tolerances: an equality's residual over its tolerance, a violated inequality's excess over its
// tolerance. Weighted so, one tolerance of the semi-major axis weighs what one tolerance of the
// eccentricity does (unweighted, in the problem's scales, a was 245 times heavier), and the
// Gauss-Newton steps converge in a few Jacobians where a least-squares SLSQP took thousands of
// flights. The Jacobian is the problem's finite differences (solve/scaled_problem.h).
#pragma once

#include <string>
#include <vector>

#include "solve/scaled_problem.h"

namespace ascent {

struct FeasibilityEnd {
  bool feasible = false;  // every constraint within `inside` of its tolerance at u
  int jacobians = 0;      // the Gauss-Newton iterations (each 2n + 1 flights or so)
  std::string words;      // why it stopped
};

// From `u` (flown) towards the point where each violation is at most `inside` times its
// tolerance (the solvers then start well inside, not on the edge); `u` is left at the least
// violated point reached. Stops early when the budget is spent or an exception is held
// (problem.stopped()).
FeasibilityEnd find_feasible_point(ScaledProblem& problem, std::vector<double>& u, double inside);

}  // namespace ascent
