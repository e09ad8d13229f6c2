// The secant method of the listing's CNVG (solve/secant.h, secant_solve).
//
// Where the reference values come from: CNVG's update computed by hand in exact rational
// arithmetic, DY = (YN - YO)/(XN - XO), DX = -YN/DY, XN = XN + DX, stop when |XO - XN| < EPS and
// fly XN once more. For y = x^2 - 2 the update reduces to x+ = (x x_prev + 2)/(x + x_prev); from
// the trials 1 and 2 (y = -1, 2):
//   x2 = (2*1 + 2)/3 = 4/3                     |x2 - x1| = 0.667
//   x3 = (4/3*2 + 2)/(10/3) = 7/5               0.0667
//   x4 = (7/5*4/3 + 2)/(41/15) = 58/41          0.0146
//   x5 = 816/577 = 1.41421143847487             4.23e-4
//   x6 = 47321/33461 = 1.4142135620573204       2.12e-6  (not yet < EPS = 2e-6)
//   x7 = 77227930/54608393 = 1.4142135623730954 3.2e-10  (< EPS: x7 is flown once more, the answer)
//
// Tolerances: each iterate is a few double operations on values computed from rounded earlier
// iterates; near the root y = x^2 - 2 carries an absolute rounding of ~2e-16, which moves the next
// iterate by ~1e-16 (the secant map does not amplify it: its sensitivity to the earlier iterates
// vanishes at the root). 1e-15 absolute on values ~1.4. Counts, statuses and exactly representable
// iterates are asserted with ==.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "secant_run.h"
#include "solve/secant.h"

namespace {

using ascent::SecantSettings;
using ascent::SecantStatus;

using ascent::testing::solve;
using ascent::testing::SolveRun;

SecantSettings settings(double g1, double g2, double tol = 2e-6, int max_iterations = 50) {
  return ascent::testing::secant_settings(g1, g2, tol, max_iterations);
}

bool square_minus_two(double x, double& y) {
  y = x * x - 2.0;
  return true;
}

TEST(NumericsSecant, IterateSequenceOfCnvgForAQuadratic) {
  const SolveRun run = solve(settings(1.0, 2.0), square_minus_two);
  ASSERT_EQ(run.result.status, SecantStatus::converged);
  const double hand[] = {1.0, 2.0, 4.0 / 3.0, 7.0 / 5.0, 58.0 / 41.0, 816.0 / 577.0, 47321.0 / 33461.0,
                         77227930.0 / 54608393.0};
  ASSERT_EQ(run.result.iterations.size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(run.result.iterations[k].value, hand[k], 1e-15);
    const double x = run.result.iterations[k].value;
    EXPECT_EQ(run.result.iterations[k].residual, x * x - 2.0);  // the residual of the value flown
  }
  EXPECT_EQ(run.result.iterations[0].value, 1.0);
  EXPECT_EQ(run.result.iterations[1].value, 2.0);
  EXPECT_NEAR(run.result.iterations.back().value, std::sqrt(2.0), 1e-15);
}

TEST(NumericsSecant, OnTrialSeesEveryTrialWithItsNextIterate) {
  const SolveRun run = solve(settings(1.0, 2.0), square_minus_two);
  ASSERT_EQ(run.seen.size(), run.result.iterations.size());
  for (std::size_t k = 0; k < run.seen.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(run.seen[k].value, run.result.iterations[k].value);
    EXPECT_EQ(run.seen[k].residual, run.result.iterations[k].residual);
    const bool has_next = k >= 1 && k + 1 < run.seen.size();  // neither the first guess nor the answer
    if (has_next) {
      EXPECT_EQ(run.seen[k].next, run.result.iterations[k + 1].value);
    } else {
      EXPECT_TRUE(std::isnan(run.seen[k].next));
    }
  }
}

TEST(NumericsSecant, ExactRootOfALinearFunctionIsFlownOnceMore) {
  // y = x - 3 from 0, 1: slope 1, x2 = 1 + 2 = 3 (|dx| = 2); y2 = 0, x3 = 3 - 0 = 3 (|dx| = 0 < EPS),
  // flown once more: trials 0, 1, 3, 3.
  const SolveRun run = solve(settings(0.0, 1.0), [](double x, double& y) {
    y = x - 3.0;
    return true;
  });
  ASSERT_EQ(run.result.status, SecantStatus::converged);
  ASSERT_EQ(run.result.iterations.size(), 4u);
  EXPECT_EQ(run.result.iterations[2].value, 3.0);
  EXPECT_EQ(run.result.iterations[3].value, 3.0);
  EXPECT_EQ(run.result.iterations[3].residual, 0.0);
}

TEST(NumericsSecant, EqualResidualsStopTheSolve) {
  // A goal that does not depend on the value: the first secant step is undefined.
  const SolveRun flat = solve(settings(1.0, 2.0), [](double, double& y) {
    y = 0.25;
    return true;
  });
  EXPECT_EQ(flat.result.status, SecantStatus::equal_residuals);
  EXPECT_EQ(flat.result.iterations.size(), 2u);
  EXPECT_EQ(flat.seen.size(), 2u);
  EXPECT_TRUE(std::isnan(flat.seen.back().next));

  // Later on: y = x - 3 below 1, -1 above. From 0, 0.5 (y = -3, -2.5): slope 1, x2 = 3 (y = -1);
  // slope 1.5 / 2.5 = 0.6, x3 = 3 + 1/0.6 = 4.667 (y = -1 = y2): stop after four trials.
  const SolveRun later = solve(settings(0.0, 0.5), [](double x, double& y) {
    y = x < 1.0 ? x - 3.0 : -1.0;
    return true;
  });
  EXPECT_EQ(later.result.status, SecantStatus::equal_residuals);
  ASSERT_EQ(later.result.iterations.size(), 4u);
  EXPECT_EQ(later.result.iterations[2].value, 3.0);
  EXPECT_NEAR(later.result.iterations[3].value, 3.0 + 1.0 / 0.6, 1e-15);
}

TEST(NumericsSecant, MaxIterationsCountsUpdatesAfterTheTwoGuesses) {
  // EPS = 0 never converges; three updates fly x2, x3, x4 = 4/3, 7/5, 58/41, then stop.
  const SolveRun run = solve(settings(1.0, 2.0, 0.0, 3), square_minus_two);
  EXPECT_EQ(run.result.status, SecantStatus::max_iterations);
  ASSERT_EQ(run.result.iterations.size(), 5u);
  EXPECT_NEAR(run.result.iterations.back().value, 58.0 / 41.0, 1e-15);
  EXPECT_EQ(run.seen.size(), 5u);
  EXPECT_TRUE(std::isnan(run.seen.back().next));

  const SolveRun none = solve(settings(1.0, 2.0, 2e-6, 0), square_minus_two);
  EXPECT_EQ(none.result.status, SecantStatus::max_iterations);
  EXPECT_EQ(none.result.iterations.size(), 2u);
}

TEST(NumericsSecant, TrialFailureAfterAGoodOneIsSteppedBackFrom) {
  // Fails at x3 = 1.4 (the fourth trial). The best trial so far is x2 = 4/3 (y = -2/9), so the
  // fifth is halfway between them, 4/3 + (1.4 - 4/3)/2 = 41/30, and the iteration goes on from
  // the pair (4/3, 41/30) to sqrt(2). (secant_robust_test.cpp tests the step back itself.)
  auto fails_near_1_4 = [](double x, double& y) {
    if (std::fabs(x - 1.4) < 1e-9) return false;
    y = x * x - 2.0;
    return true;
  };
  const SolveRun run = solve(settings(1.0, 2.0), fails_near_1_4);
  EXPECT_EQ(run.result.status, SecantStatus::converged);
  ASSERT_GE(run.result.iterations.size(), 5u);
  EXPECT_NEAR(run.result.iterations[3].value, 1.4, 1e-15);  // the computed x3, within an ulp or two of 7/5
  EXPECT_TRUE(std::isnan(run.result.iterations[3].residual));
  EXPECT_NEAR(run.result.iterations[4].value, 41.0 / 30.0, 1e-15);
  // A path other than the hand-worked one: converged when a step fell below EPS = 2e-6, which
  // leaves an error of the order of EPS^2 (the secant error is ~ f''/(2f') times the last two),
  // measured 1.05e-13; 1e-11 bounds it.
  EXPECT_NEAR(run.result.iterations.back().value, std::sqrt(2.0), 1e-11);
  ASSERT_EQ(run.seen.size(), run.result.iterations.size());
  EXPECT_EQ(run.seen[2].next, run.result.iterations[3].value);
  EXPECT_EQ(run.seen[3].next, run.result.iterations[4].value);  // the failed trial shows its step back

  // The first guess failing: nothing good to step back toward, the solve stops there.
  const SolveRun first = solve(settings(1.4, 2.0), fails_near_1_4);
  EXPECT_EQ(first.result.status, SecantStatus::trial_failed);
  EXPECT_EQ(first.result.iterations.size(), 1u);
  EXPECT_EQ(first.seen.size(), 1u);
  // The second guess failing is stepped back from, toward the first: 2 + (1.4 - 2)/2 = 1.7.
  const SolveRun second = solve(settings(2.0, 1.4), fails_near_1_4);
  EXPECT_EQ(second.result.status, SecantStatus::converged);
  ASSERT_GE(second.result.iterations.size(), 3u);
  EXPECT_NEAR(second.result.iterations[2].value, 1.7, 1e-15);
}

}  // namespace
