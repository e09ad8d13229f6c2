// Regressions of issue 15 (robust targeting), each a solve of a shipped mission with one `--set`
// that the solvers used to fail and now converge, or must still fail honestly:
// - Problem 1 with its tilt starting 6 s into burn1: the second guess, -0.005 rad/s, hits the
//   ground in burn2; the solve used to end there. Now trial 3 is -0.003 (halfway back to the first
//   guess, exact in binary as -0.001 + (-0.005 + 0.001)/2) and the target converges.
// - A low-thrust upper stage (burn2 at 40000 lbf) whose second guess, -0.01 rad/s, hits the
//   ground: the same step back (before: exit 1 in trial 2).
// - Start 7.25 s: the step fell below tolerance (2e-6 rad/s) while psi missed by -1.39e-6 rad
//   (goal_tolerance 1e-6 rad): the solve used to fail goal_missed; one more update meets it.
// - Problem 1 with a goal tolerance of 1e-18 rad, below what psi's rounding resolves: the steps
//   reach zero with the goal still missed; that must stay goal_missed, not a loop.
// - The Newton fixture with a step tolerance of 1e-2 rad/s, larger than the amplitudes: its
//   steps are small at once; it used to fail goal_missed with the goals thousands of metres off.
// The goals are the contract's (|psi| <= 1e-6 rad, |altitude - 185.2 km| <= 1 m at the end); the
// iterate values asserted are exact binary fractions of the guesses; no recorded flight numbers,
// so these hold for any correct integration.
#include <gtest/gtest.h>

#include <cmath>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

Summary solve_with(const std::string& mission, const std::vector<Override>& overrides) {
  return solve_mission(load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/" + mission, overrides));
}

TEST(Regression, SecantStepsBackFromAGroundImpact) {
  const Summary s = solve_with("missions/rally6/problem-1.yaml", {{"burn1.tilt.start", "6 s"}});
  ASSERT_TRUE(s.ok()) << s.reason;
  const TargetResult& t = s.targets.front();
  ASSERT_GE(t.iterations.size(), 3u);
  ASSERT_TRUE(t.iterations[1].failure.has_value());
  EXPECT_EQ(*t.iterations[1].failure, Termination::ground_impact);
  EXPECT_EQ(t.iterations[1].values.front(), -0.005);
  EXPECT_TRUE(std::isnan(t.iterations[1].residuals.front()));
  EXPECT_NE(t.iterations[1].failure_reason.find("ground impact"), std::string::npos);
  EXPECT_EQ(t.iterations[2].values.front(), -0.003);
  EXPECT_FALSE(t.iterations[2].failure.has_value());
  EXPECT_LE(std::fabs(s.final->flight_path_angle_rad), 1e-6);
}

TEST(Regression, LowThrustUpperStageStepsBackFromItsSecondGuess) {
  // burn2 at 40000 lbf (thrust/weight 0.33 at its start) with guesses -0.001, -0.01 rad/s: the
  // second turns it into the ground in burn2; halfway back, -0.0055, flies.
  const Summary s = solve_with("missions/rally6/problem-1.yaml",
                               {{"burn2.vacuum_thrust", "40000 lbf"}, {"targets.1.guesses", "[-0.001, -0.01]"}});
  ASSERT_TRUE(s.ok()) << s.reason;
  const std::vector<TargetIterate>& it = s.targets.front().iterations;
  ASSERT_GE(it.size(), 3u);
  ASSERT_TRUE(it[1].failure.has_value());
  EXPECT_EQ(*it[1].failure, Termination::ground_impact);
  EXPECT_EQ(it[2].values.front(), -0.001 + (-0.01 + 0.001) / 2.0);
  EXPECT_LE(std::fabs(s.final->flight_path_angle_rad), 1e-6);
}

TEST(Regression, SmallStepWithTheGoalMissedIteratesOn) {
  const Summary s = solve_with("missions/rally6/problem-1.yaml", {{"burn1.tilt.start", "7.25 s"}});
  ASSERT_TRUE(s.ok()) << s.reason;
  const std::vector<TargetIterate>& it = s.targets.front().iterations;
  // A step below the tolerance before the last one, whose goal missed: the one the old solver
  // stopped at.
  bool small_step_missing = false;
  for (std::size_t k = 1; k + 1 < it.size(); ++k) {
    const bool small = std::fabs(it[k].values[0] - it[k - 1].values[0]) < 2e-6;
    small_step_missing = small_step_missing || (small && std::fabs(it[k].residuals[0]) > 1e-6);
  }
  EXPECT_TRUE(small_step_missing);
  EXPECT_LE(std::fabs(s.final->flight_path_angle_rad), 1e-6);
}

TEST(Regression, GoalBelowTheRoundingIsStillGoalMissed) {
  const Summary s = solve_with("missions/rally6/problem-1.yaml", {{"targets.1.goal_tolerance", "1e-18 rad"}});
  EXPECT_EQ(s.termination, Termination::goal_missed);
  EXPECT_NE(s.reason.find("the secant step stalled"), std::string::npos) << s.reason;
  EXPECT_LT(s.targets.front().iterations.size(), 52u);  // stopped by the stall, not by max_iterations
}

TEST(Regression, NewtonCoarseStepToleranceIsNotConvergence) {
  const Summary s = solve_with("tests/fixtures/newton/two-tilts.yaml", {{"targets.1.tolerance", "[1e-2, 1e-2]"}});
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_LE(std::fabs(s.final->flight_path_angle_rad), 1e-6);
  EXPECT_LE(std::fabs(s.final->altitude_m - 185200.0), 1.0);
}

}  // namespace
}  // namespace ascent
