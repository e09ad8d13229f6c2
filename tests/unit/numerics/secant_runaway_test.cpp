// The secant method's runaway bound (solve/secant.h, secant_step_bound): a step longer than 100
// times the guesses' scale is not flown; the solve stops with runaway_step and the rejected iterate.
//
// Where the reference values come from: the CNVG update by hand. For y = 1 + 1e-9 x from guesses
// 1, 2 the slope is 1e-9 and the next iterate x = 2 - (1 + 2e-9)/1e-9 = -1e9 (to rounding), a step
// of ~1e9 against a bound of 100 * max(|2 - 1|, 1, 2) = 200. A function whose first step is just
// inside the bound (y = x - 201 from 0, 1: step 200 = the bound) converges as before. Bounds and
// counts are exact; the rejected iterate is a few double operations from exact inputs, 1e-6
// relative is far looser than its rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solve/secant.h"

namespace {

using ascent::SecantSettings;
using ascent::SecantStatus;

SecantSettings guesses(double g1, double g2) {
  SecantSettings s;
  s.first_guess = g1;
  s.second_guess = g2;
  return s;
}

TEST(NumericsSecantRunaway, BoundIsAHundredTimesTheGuessesScale) {
  EXPECT_EQ(ascent::secant_step_bound(guesses(1.0, 2.0)), 200.0);              // the larger guess
  EXPECT_EQ(ascent::secant_step_bound(guesses(-1.0, 1.0)), 200.0);             // the span
  EXPECT_EQ(ascent::secant_step_bound(guesses(-0.01, -0.013)), 100.0 * 0.013);  // run 3's guesses
}

TEST(NumericsSecantRunaway, NearlyFlatGoalStopsBeforeFlyingTheStep) {
  std::vector<double> flown;
  std::vector<double> next_seen;
  const auto result = ascent::secant_solve(
      guesses(1.0, 2.0),
      [&](double x, double& y) {
        flown.push_back(x);
        y = 1.0 + 1e-9 * x;
        return true;
      },
      [&](double, double, double next) { next_seen.push_back(next); });
  EXPECT_EQ(result.status, SecantStatus::runaway_step);
  EXPECT_EQ(flown, (std::vector<double>{1.0, 2.0}));  // the runaway iterate was never flown
  ASSERT_EQ(result.iterations.size(), 2u);
  EXPECT_NEAR(result.runaway_next, -1e9, 1e-6 * 1e9);
  // The live log saw the rejected iterate as the second trial's next value.
  ASSERT_EQ(next_seen.size(), 2u);
  EXPECT_EQ(next_seen[1], result.runaway_next);
}

TEST(NumericsSecantRunaway, StepsBeyondTheBoundStopAndStepsAtItAreTaken) {
  const auto result = ascent::secant_solve(
      guesses(0.0, 1.0),
      [](double x, double& y) {
        y = x - 201.0;
        return true;
      },
      [](double, double, double) {});
  EXPECT_EQ(ascent::secant_step_bound(guesses(0.0, 1.0)), 100.0);
  // Step 1 -> 201 is 200, beyond the bound of 100: stopped.
  EXPECT_EQ(result.status, SecantStatus::runaway_step);
  EXPECT_EQ(result.runaway_next, 201.0);
  const auto inside = ascent::secant_solve(
      guesses(0.0, 1.0),
      [](double x, double& y) {
        y = x - 101.0;
        return true;
      },
      [](double, double, double) {});
  EXPECT_EQ(inside.status, SecantStatus::converged);  // step exactly 100: allowed
  EXPECT_EQ(inside.iterations.back().value, 101.0);
}

TEST(NumericsSecantRunaway, NonFiniteStepIsARunaway) {
  // An infinite residual makes the slope infinite and the step NaN (inf / inf): not flown.
  const auto result = ascent::secant_solve(
      guesses(1.0, 2.0),
      [](double x, double& y) {
        y = x < 1.5 ? 1.0 : INFINITY;
        return true;
      },
      [](double, double, double) {});
  EXPECT_EQ(result.status, SecantStatus::runaway_step);
  EXPECT_FALSE(std::isfinite(result.runaway_next));
}

}  // namespace
