// The secant method where the listing would have stopped (solve/secant.h): a trial that fails after
// a good one is stepped back from, halfway toward the best trial so far; a step below EPS whose
// goal still misses goes on iterating, and ends with goal_missed only when it stalled.
//
// Where the reference values come from: CNVG's update by hand, DY = (YN - YO)/(XN - XO),
// DX = -YN/DY, on functions whose values are exact in binary (y = x - 3; y = x^2 - 2 from the
// trials 1 and 2, whose iterates 4/3, 7/5, 58/41, ... are worked out in secant_test.cpp), with the
// step back x_best + (x_failed - x_best)/2, also exact here. So values, counts and statuses are
// asserted with ==; the x^2 - 2 iterates carry the 1e-15 of secant_test.cpp (rounding of ~2e-16 in
// y near the root, not amplified by the secant map).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "secant_run.h"
#include "solve/secant.h"

namespace {

using ascent::SecantSettings;
using ascent::SecantStatus;

using ascent::testing::solve;
using ascent::testing::SolveRun;

SecantSettings settings(double g1, double g2, double tol, double goal_tolerance) {
  return ascent::testing::secant_settings(g1, g2, tol, 50, goal_tolerance);
}

// y = x - 3 whose flight fails above `edge` (a trial that hits the ground, say).
auto line_failing_above(double edge) {
  return [edge](double x, double& y) {
    if (x > edge) return false;
    y = x - 3.0;
    return true;
  };
}

TEST(NumericsSecantRobust, SecondGuessFailingIsSteppedBackFromAndConverges) {
  // Guesses 0 (y = -3) and 10 (fails): back to 5 (y = 2); the pair (0, 5) gives slope 1 and 3, the
  // root; its step 2 is not small, so 3 is flown, then the zero step, and 3 once more.
  const SolveRun run = solve(settings(0.0, 10.0, 1e-6, 1e-9), line_failing_above(5.0));
  ASSERT_EQ(run.result.status, SecantStatus::converged);
  EXPECT_EQ(run.result.step_backs, 1);
  const std::vector<double> flown = {0.0, 10.0, 5.0, 3.0, 3.0};
  ASSERT_EQ(run.result.iterations.size(), flown.size());
  for (std::size_t k = 0; k < flown.size(); ++k) EXPECT_EQ(run.result.iterations[k].value, flown[k]) << k;
  EXPECT_TRUE(std::isnan(run.result.iterations[1].residual));  // the failed trial is kept, without residual
  // The log sees the failed trial with the step back as its next value.
  ASSERT_EQ(run.seen.size(), flown.size());
  EXPECT_EQ(run.seen[1].value, 10.0);
  EXPECT_TRUE(std::isnan(run.seen[1].residual));
  EXPECT_EQ(run.seen[1].next, 5.0);
  EXPECT_EQ(run.seen[2].next, 3.0);
}

TEST(NumericsSecantRobust, StepBackHalvesUntilATrialFlies) {
  // Failing above 1.5: from the best trial 0, 10 -> 5 -> 2.5 -> 1.25 (y = -1.75), three halvings.
  const SolveRun run = solve(settings(0.0, 10.0, 1e-6, 1e-9), line_failing_above(1.5));
  const std::vector<double> flown = {0.0, 10.0, 5.0, 2.5, 1.25};
  ASSERT_GE(run.result.iterations.size(), flown.size());
  for (std::size_t k = 0; k < flown.size(); ++k) EXPECT_EQ(run.result.iterations[k].value, flown[k]) << k;
  EXPECT_EQ(run.result.iterations[4].residual, -1.75);
  // The next secant step, from the pair (0, 1.25), is the root 3: it fails too, and the step back
  // starts from the best trial, 1.25: 1.25 + (3 - 1.25)/2 = 2.125.
  ASSERT_GE(run.result.iterations.size(), 7u);
  EXPECT_EQ(run.result.iterations[5].value, 3.0);
  EXPECT_EQ(run.result.iterations[6].value, 2.125);
}

TEST(NumericsSecantRobust, RootBeyondTheFailingRegionEndsWithTheLastFailure) {
  // The root 3 lies where every trial fails: the iterates creep to the edge 1.5 until the ten
  // halvings from the best trial all fail. It must stop there (trial_failed), not loop, with
  // every trial kept and each failed one without residual.
  const SolveRun run = solve(settings(0.0, 10.0, 1e-6, 1e-9), line_failing_above(1.5));
  EXPECT_EQ(run.result.status, SecantStatus::trial_failed);
  EXPECT_TRUE(std::isnan(run.result.iterations.back().residual));
  EXPECT_GT(run.result.iterations.back().value, 1.5);
  EXPECT_EQ(run.seen.size(), run.result.iterations.size());
  EXPECT_TRUE(std::isnan(run.seen.back().next));
  int failed = 0;
  for (const auto& it : run.result.iterations) {
    if (std::isnan(it.residual)) {
      ++failed;
      EXPECT_GT(it.value, 1.5);
    } else {
      EXPECT_LE(it.value, 1.5);
      EXPECT_EQ(it.residual, it.value - 3.0);
    }
  }
  EXPECT_EQ(failed, run.result.step_backs + 1);  // each step back follows one failure; the last has none
  // Bounded: at most kSecantStepBacks halvings after each of the 50 updates.
  EXPECT_LE(run.result.iterations.size(), std::size_t(2 + 50 * (1 + ascent::kSecantStepBacks)));
}

TEST(NumericsSecantRobust, FirstGuessFailingHasNothingToStepBackTo) {
  const SolveRun run = solve(settings(10.0, 0.0, 1e-6, 1e-9), line_failing_above(5.0));
  EXPECT_EQ(run.result.status, SecantStatus::trial_failed);
  EXPECT_EQ(run.result.iterations.size(), 1u);
  EXPECT_EQ(run.result.step_backs, 0);
}

TEST(NumericsSecantRobust, SmallStepWithTheGoalMissedKeepsIterating) {
  // EPS = 0.1 on y = x^2 - 2: the step 4/3 -> 7/5 (0.0667) is below EPS, but y(7/5) = -0.04
  // misses a goal tolerance of 1e-12, as do 58/41 (1.2e-3), 816/577 (-6.0e-6) and 47321/33461
  // (-8.9e-10); each small step cuts the miss far below half, so the iteration goes on to
  // 77227930/54608393, whose residual (8.9e-16) meets it: the same eight trials as with EPS = 2e-6.
  const SolveRun run = solve(settings(1.0, 2.0, 0.1, 1e-12), [](double x, double& y) {
    y = x * x - 2.0;
    return true;
  });
  ASSERT_EQ(run.result.status, SecantStatus::converged);
  ASSERT_EQ(run.result.iterations.size(), 8u);
  EXPECT_NEAR(run.result.iterations.back().value, 77227930.0 / 54608393.0, 1e-15);
  // Without a goal tolerance it is CNVG's step test alone: 7/5, after the first small step.
  const SolveRun step_only = solve(settings(1.0, 2.0, 0.1, std::numeric_limits<double>::infinity()),
                                   [](double x, double& y) {
                                     y = x * x - 2.0;
                                     return true;
                                   });
  ASSERT_EQ(step_only.result.status, SecantStatus::converged);
  ASSERT_EQ(step_only.result.iterations.size(), 4u);
  EXPECT_NEAR(step_only.result.iterations.back().value, 7.0 / 5.0, 1e-15);
}

TEST(NumericsSecantRobust, SmallStepThatDoesNotHalveTheMissIsGoalMissed) {
  // No root: y = x - 1 below 1, a constant 1e-3 from 1 on (a goal that jumps past zero). From 0
  // and 0.5 (slope 1) the step lands on 1 (y = 1e-3); from the pair (0.5, 1) the slope is
  // 0.501/0.5 = 1.002 and the next iterate 1 - 0.001/1.002 = 0.99900199600798..., a step of
  // 9.98e-4 below EPS = 2e-3 whose residual -9.98e-4 is not half of 1e-3: stalled, goal_missed.
  const SolveRun run = solve(settings(0.0, 0.5, 2e-3, 1e-9), [](double x, double& y) {
    y = x < 1.0 ? x - 1.0 : 1e-3;
    return true;
  });
  EXPECT_EQ(run.result.status, SecantStatus::goal_missed);
  ASSERT_EQ(run.result.iterations.size(), 4u);
  EXPECT_EQ(run.result.iterations[2].value, 1.0);
  EXPECT_NEAR(run.result.iterations[3].value, 1.0 - 0.001 / 1.002, 1e-15);
  EXPECT_TRUE(std::isnan(run.seen.back().next));
}

}  // namespace
