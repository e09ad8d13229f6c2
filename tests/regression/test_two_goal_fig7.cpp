// The mission that replaces the report's Fig. 7 reading (missions/rally6/fig7-two-goals.yaml):
// both tilt amplitudes varied by Newton's method from Run 2's values (-0.006, -0.007034643 rad/s,
// the reference page's Appendix D corrected) to psi = 0 and 185.2 km at 290 s.
// - Convergence: Newton's method with a forward-difference Jacobian, then Broyden's update while
//   each step halves the residual, converges superlinearly near the root; measured, the scaled
//   residual falls 3e4 -> 3.8e3 -> 319 -> 26 -> 0.35 -> 1.1e-4 -> 1.2e-7 in six updates, nine
//   flights (a Jacobian by differences every step took four updates, thirteen flights).
//   Asserted: converged within 6 updates, and the update before the last at least 100 times
//   smaller than the one before it (the last one sits near the rounding floor).
// - An independent check: Problem 2's one-variable secant (burn2's amplitude for psi = 0), with
//   burn1's amplitude fixed at Newton's value, must land on the same point, 185.2 km at 290 s, to
//   the goal tolerances (1 m, 1e-6 rad) and the secant's own step (2e-6 rad/s moves the altitude
//   by ~2 m at most here, hence 5 m).
// - The speed against the report's v' = 7.833 km/s read off Fig. 7: within 0.003 km/s (a hand
//   reading of a curve through three points; the mission's description explains the 2.2 m/s).
// - The loss-budget columns of every trajectory row close (ideal - losses = speed, to 1e-9
//   relative: the same RK4 steps integrate all of them), and the last row's equal the summary's.
#include <gtest/gtest.h>

#include <cmath>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

MissionSettings fig7_mission() {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/fig7-two-goals.yaml");
}

double scaled(const TargetIterate& it, const TargetSettings& t) {
  return std::hypot(it.residuals[0] / t.goals[0].tolerance, it.residuals[1] / t.goals[1].tolerance);
}

TEST(TwoGoalFig7, ConvergesFromRun2) {
  const MissionSettings m = fig7_mission();
  std::vector<TrajectoryRow> rows;
  SolveObservers observers;
  observers.on_trajectory = [&](const TrajectoryRow& row) { rows.push_back(row); };
  const Summary s = solve_mission(m, observers);
  ASSERT_TRUE(s.ok()) << s.reason;
  const TargetResult& r = s.targets.at(0);
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.values.size(), 2u);
  EXPECT_EQ(r.iterations.front().values, (std::vector<double>{-0.006, -0.007034643}));
  ASSERT_LE(r.iterations.size(), 7u);  // the start and at most 6 updates
  const std::size_t n = r.iterations.size();
  EXPECT_LT(scaled(r.iterations[n - 2], m.targets[0]), 1e-2 * scaled(r.iterations[n - 3], m.targets[0]));
  EXPECT_NEAR(s.final->altitude_m, 185200.0, 1.0);
  EXPECT_NEAR(s.final->flight_path_angle_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.final->speed_m_s, 7833.0, 3.0);

  ASSERT_FALSE(rows.empty());
  for (const TrajectoryRow& row : rows) {
    const double losses = row.gravity_loss_m_s + row.drag_loss_m_s + row.steering_loss_m_s + row.back_pressure_loss_m_s;
    EXPECT_NEAR(row.ideal_delta_v_m_s - losses, row.state.speed_m_s, 1e-9 * std::max(1.0, row.state.speed_m_s))
        << "t = " << row.state.time_s;
  }
  EXPECT_EQ(rows.back().gravity_loss_m_s, s.budget->gravity_loss_m_s);
  EXPECT_EQ(rows.back().drag_loss_m_s, s.budget->drag_loss_m_s);
  EXPECT_EQ(rows.back().steering_loss_m_s, s.budget->steering_loss_m_s);
  EXPECT_EQ(rows.back().back_pressure_loss_m_s, s.budget->back_pressure_loss_m_s);
  EXPECT_EQ(rows.back().ideal_delta_v_m_s, s.budget->integrated_ideal_m_s);
}

TEST(TwoGoalFig7, TheSecantOnBurn2LandsOnTheSamePoint) {
  const MissionSettings two_goal = fig7_mission();
  const Summary newton = solve_mission(two_goal);
  ASSERT_TRUE(newton.ok()) << newton.reason;

  MissionSettings m = two_goal;
  m.stages[0].tilt->amplitude_rad_s = newton.targets[0].values[0];
  TargetSettings secant;
  secant.method = TargetMethod::secant;
  secant.vary = {{"burn2.tilt.amplitude", {2, StageField::tilt_amplitude}, -0.01, 2e-6}};
  secant.second_guess = -0.008;
  secant.at_stage_index = 3;
  secant.goals = {{GoalKind::flight_path_angle, 0.0, 1e-6, {}}};
  m.targets = {secant};
  m.expect.reset();
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_NEAR(s.targets[0].values[0], newton.targets[0].values[1], 2e-6);
  EXPECT_NEAR(s.final->altitude_m, 185200.0, 5.0);
  EXPECT_NEAR(s.final->speed_m_s, newton.final->speed_m_s, 0.05);
}

}  // namespace
}  // namespace ascent
