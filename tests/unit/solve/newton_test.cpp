// Newton's method with a finite-difference Jacobian and Broyden's update (solve/newton.h) on
// problems whose answers are known in closed form: a linear system (one step, exact to the
// difference error), two circles' intersection (fast convergence, checked by the residual
// sequence), a singular Jacobian (a goal that no variable moves), step limiting on an overshooting
// function, failed trials stepped back from, Broyden's secant condition (exact to rounding,
// 1e-12 on values of order 1), a coarse step tolerance and a goal without a root. Tolerances are
// the solver's own step tolerance unless stated; 1e-6 where a value depends on a difference
// quotient (step 1.5e-8 relative, error ~1e-8 of the derivative, times a step of ~10).
#include <gtest/gtest.h>

#include <cmath>

#include "solve/newton.h"

namespace ascent {
namespace {

NewtonSettings settings2(double x0, double y0) {
  NewtonSettings s;
  s.start = {x0, y0};
  s.tolerance = {1e-10, 1e-10};
  s.goal_scale = {1.0, 1.0};
  s.max_iterations = 30;
  return s;
}

// x^2 + y^2 = 4 and (x - 1)^2 + y^2 = 3: x = 1, y = sqrt(3).
bool two_circles(const std::vector<double>& v, std::vector<double>& f) {
  f[0] = v[0] * v[0] + v[1] * v[1] - 4.0;
  f[1] = (v[0] - 1) * (v[0] - 1) + v[1] * v[1] - 3.0;
  return true;
}

TEST(Newton, LinearSystemSolvedDirectly) {
  std::vector<double> x;
  ASSERT_TRUE(solve_linear_system({{2, 1}, {1, 3}}, {3, 5}, x));
  EXPECT_NEAR(x[0], 0.8, 1e-15);
  EXPECT_NEAR(x[1], 1.4, 1e-15);
  // Columns of very different scale (rad/s against s) are handled by the column scaling.
  ASSERT_TRUE(solve_linear_system({{1e-6, 100}, {3e-6, 1}}, {1, 2}, x));
  EXPECT_NEAR(1e-6 * x[0] + 100 * x[1], 1.0, 1e-12);
  EXPECT_NEAR(3e-6 * x[0] + 1 * x[1], 2.0, 1e-12);
  EXPECT_FALSE(solve_linear_system({{1, 2}, {2, 4}}, {1, 2}, x));
}

TEST(Newton, TwoCirclesConvergeQuadratically) {
  const NewtonResult r = newton_solve(settings2(2.0, 1.0), two_circles);
  ASSERT_EQ(r.status, NewtonStatus::converged);
  EXPECT_NEAR(r.iterations.back().values[0], 1.0, 1e-9);
  EXPECT_NEAR(r.iterations.back().values[1], std::sqrt(3.0), 1e-9);
  // Fast convergence: Broyden's steps are superlinear, Newton's quadratic; at least one step,
  // once the residual is small, must square it (within a factor 10), which linear convergence
  // never does.
  int quadratic_steps = 0;
  for (std::size_t k = 1; k + 1 < r.iterations.size(); ++k) {
    const double a = std::fabs(r.iterations[k].residuals[1]), b = std::fabs(r.iterations[k + 1].residuals[1]);
    if (a < 1e-2 && a > 1e-12 && b < 10 * a * a) ++quadratic_steps;
  }
  EXPECT_GE(quadratic_steps, 1);
}

TEST(Newton, SingularJacobianIsReported) {
  // The second goal does not depend on either variable.
  auto trial = [](const std::vector<double>& v, std::vector<double>& f) {
    f[0] = v[0] + v[1] - 1.0;
    f[1] = 0.5;
    return true;
  };
  EXPECT_EQ(newton_solve(settings2(0.0, 0.0), trial).status, NewtonStatus::singular_jacobian);
}

TEST(Newton, StepLimitingTamesAnOvershoot) {
  // atan(x) = 0 from x = 3: a full Newton step jumps to -x(1+x^2)atan(x)... ~ -37 and diverges;
  // backtracking keeps the residual decreasing and converges.
  NewtonSettings s;
  s.start = {3.0};
  s.tolerance = {1e-12};
  s.goal_scale = {1.0};
  auto trial = [](const std::vector<double>& v, std::vector<double>& f) {
    f[0] = std::atan(v[0]);
    return true;
  };
  const NewtonResult r = newton_solve(s, trial);
  ASSERT_EQ(r.status, NewtonStatus::converged);
  EXPECT_NEAR(r.iterations.back().values[0], 0.0, 1e-12);
  for (std::size_t k = 1; k < r.iterations.size(); ++k)
    EXPECT_LE(std::fabs(r.iterations[k].residuals[0]), std::fabs(r.iterations[k - 1].residuals[0]));
}

TEST(Newton, FailedTrialsAreSteppedBackFromUntilTheyAreTooClose) {
  // The root 5 lies where every flight fails (beyond 1): the line search halves the step from
  // the current iterate on each failure, creeping to the edge, until 40 halvings from one iterate
  // all fail. It stops with trial_failed (not a loop), every failed trial kept without residuals.
  auto trial = [](const std::vector<double>& v, std::vector<double>& f) {
    f[0] = v[0] - 5.0;
    return v[0] < 1.0;  // the flight fails beyond 1
  };
  NewtonSettings s;
  s.start = {0.0};
  s.tolerance = {1e-9};
  s.goal_scale = {1.0};
  const NewtonResult r = newton_solve(s, trial);
  EXPECT_EQ(r.status, NewtonStatus::trial_failed);
  EXPECT_TRUE(r.iterations.back().residuals.empty());
  std::size_t failed = 0;
  for (const NewtonIterate& it : r.iterations) {
    if (it.residuals.empty()) {
      ++failed;
      EXPECT_GE(it.values[0], 1.0);
    } else {
      EXPECT_LT(it.values[0], 1.0);
    }
    EXPECT_GE(it.trial, 1u);
    EXPECT_LE(it.trial, r.trials);
  }
  EXPECT_GT(failed, 1u);  // the earlier failures were stepped back from
  EXPECT_GT(r.iterations[r.iterations.size() - 2].values[0], 0.5);  // it came near the edge
}

TEST(Newton, FailedCandidateIsSteppedBackFromAndConverges) {
  // atan(x) = 0 from 3, flights failing below -5: the full step (f' = 1/10, to 3 - 10 atan 3 =
  // -9.49) fails and is kept as a failed iterate; the halved one (-3.2) flies but does not
  // improve, the quartered one (-0.12) does, and the iteration converges to 0.
  NewtonSettings s;
  s.start = {3.0};
  s.tolerance = {1e-12};
  s.goal_scale = {1.0};
  auto trial = [](const std::vector<double>& v, std::vector<double>& f) {
    if (v[0] < -5.0) return false;
    f[0] = std::atan(v[0]);
    return true;
  };
  const NewtonResult r = newton_solve(s, trial);
  ASSERT_EQ(r.status, NewtonStatus::converged);
  EXPECT_NEAR(r.iterations.back().values[0], 0.0, 1e-12);
  ASSERT_GE(r.iterations.size(), 3u);
  EXPECT_TRUE(r.iterations[1].residuals.empty());
  EXPECT_NEAR(r.iterations[1].values[0], 3.0 - 10.0 * std::atan(3.0), 1e-6);  // to the difference error
  EXPECT_NEAR(r.iterations[2].values[0], 3.0 - 2.5 * std::atan(3.0), 1e-6);
  for (std::size_t k = 2; k < r.iterations.size(); ++k) EXPECT_FALSE(r.iterations[k].residuals.empty()) << k;
}

TEST(Newton, BroydenSparesTheDifferenceJacobians) {
  // The two circles again: after the first Jacobian by differences, Broyden's update carries the
  // rest while each step at least halves the residual, so fewer Jacobians are built than updates
  // taken, and the flights stay below the 1 + 3 per update of rebuilding every step.
  const NewtonResult r = newton_solve(settings2(2.0, 1.0), two_circles);
  ASSERT_EQ(r.status, NewtonStatus::converged);
  const std::size_t updates = r.iterations.size() - 1;
  EXPECT_GE(r.broyden_updates, 1u);
  EXPECT_LT(r.difference_jacobians, updates);
  EXPECT_LT(r.trials, 1 + 3 * updates);
  EXPECT_NEAR(r.iterations.back().values[1], std::sqrt(3.0), 1e-9);
}

TEST(Newton, BroydenUpdateReproducesTheStep) {
  // After the update J dx = df exactly (the secant condition), whatever J was; a step along one
  // variable leaves the other column alone.
  std::vector<std::vector<double>> j = {{1.0, 2.0}, {3.0, 4.0}};
  broyden_update(j, {0.5, 0.0}, {2.0, -1.0}, {1.0, 1.0});
  EXPECT_DOUBLE_EQ(j[0][0] * 0.5, 2.0);
  EXPECT_DOUBLE_EQ(j[1][0] * 0.5, -1.0);
  EXPECT_EQ(j[0][1], 2.0);
  EXPECT_EQ(j[1][1], 4.0);
  // In scaled variables the step is weighed by 1/scale^2; J dx = df still holds.
  std::vector<std::vector<double>> k = {{1.0, 2.0}, {3.0, 4.0}};
  broyden_update(k, {1e-3, 2.0}, {0.7, 0.1}, {1e-6, 1.0});
  EXPECT_NEAR(k[0][0] * 1e-3 + k[0][1] * 2.0, 0.7, 1e-12);
  EXPECT_NEAR(k[1][0] * 1e-3 + k[1][1] * 2.0, 0.1, 1e-12);
}

TEST(Newton, SmallStepWithTheGoalMissedKeepsIterating) {
  // exp(x) = 2, x + y^3 = 3 with a step tolerance of 1e-2, far coarser than the goal's 1e-9: the
  // early small steps miss the goals, so the iteration goes on until they hold.
  NewtonSettings s;
  s.start = {1.0, 1.0};
  s.tolerance = {1e-2, 1e-2};
  s.goal_scale = {1e-9, 1e-9};
  auto trial = [](const std::vector<double>& v, std::vector<double>& f) {
    f[0] = std::exp(v[0]) - 2.0;
    f[1] = v[0] + v[1] * v[1] * v[1] - 3.0;
    return true;
  };
  const NewtonResult r = newton_solve(s, trial);
  ASSERT_EQ(r.status, NewtonStatus::converged);
  EXPECT_LE(std::fabs(r.iterations.back().residuals[0]), 1e-9);
  EXPECT_LE(std::fabs(r.iterations.back().residuals[1]), 1e-9);
  EXPECT_NEAR(r.iterations.back().values[0], std::log(2.0), 1e-9);
}

TEST(Newton, MinimumThatIsNotARootIsGoalMissed) {
  // x^2 + 1 = 0 has no root: from 1 the steps close in on the minimum at 0, a step below the
  // tolerance 0.1 leaves the residual near 1 without halving it: goal_missed, in a few flights.
  NewtonSettings s;
  s.start = {1.0};
  s.tolerance = {0.1};
  s.goal_scale = {1e-6};
  auto trial = [](const std::vector<double>& v, std::vector<double>& f) {
    f[0] = v[0] * v[0] + 1.0;
    return true;
  };
  const NewtonResult r = newton_solve(s, trial);
  EXPECT_EQ(r.status, NewtonStatus::goal_missed);
  // Where it stops: within the step tolerance of the minimum, x = 0 (closed form), so the residual
  // is the minimum's 1 plus x^2 < 0.01 (measured: x = 0.0274, 1.00075, after 21 flights).
  EXPECT_LT(std::fabs(r.iterations.back().values[0]), 0.1);
  EXPECT_LT(r.iterations.back().residuals[0], 1.01);
  EXPECT_LT(r.iterations.back().residuals[0], r.iterations.front().residuals[0]) << "it descended from 2";
  EXPECT_LT(r.trials, 50u);
}

TEST(Newton, MaxIterationsIsReported) {
  auto trial = [](const std::vector<double>& v, std::vector<double>& f) {
    f[0] = std::cbrt(v[0]);  // Newton on x^(1/3) doubles |x| each step: never converges
    return true;
  };
  NewtonSettings s;
  s.start = {1.0};
  s.tolerance = {1e-9};
  s.goal_scale = {1.0};
  s.max_iterations = 5;
  EXPECT_EQ(newton_solve(s, trial).status, NewtonStatus::max_iterations);
}

}  // namespace
}  // namespace ascent
