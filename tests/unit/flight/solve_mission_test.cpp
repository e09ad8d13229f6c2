// solve_mission on the report's vehicle: a duration target moves the later stages in time, and a
// converged target's value and residual are those of the last trial, which the final flight from
// launch reproduces bit for bit.
//
// Where the reference values come from:
//  * Times: the plan's start times are the durations summed in flight order, so with coast1
//    lasting D the stage ends are 120, 120 + D, (120 + D) + 150, ((120 + D) + 150) + 10 s; the
//    test sums them in that order and compares with ==.
//  * Residuals: the goal quantity of the final flight minus the goal value, read off the summary
//    (no hand number: the property is equality with the last trial).
//  * Run 2 of Appendix D (burn1 tilt (-0.006, 10, 25), burn2 tilt (C, 5 s after its start, 140),
//    secant on C from -0.01 and -0.008, psi = 0 at 290 s) converges to C = -7.034643e-3; the
//    reference page expects ~3e-4 relative agreement on converged tilt amplitudes (the report's
//    lb/lbf factors against the exact ones used here), asserted with that tolerance.
// Tolerances: == wherever the property is equality; 3e-4 relative against the printed report.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../../regression/report_vehicle.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "physics/tilt.h"
#include "solve/solve_mission.h"

namespace {

using namespace ascent;

// Coast1's duration chosen so psi = 0.5 rad at the end of coast1 (about 135 s from launch:
// psi is 0.5209 at 130 s and falls ~0.004 rad/s in the coast).
MissionSettings duration_mission() {
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.006, 10.0, 25.0}, TiltSettings{-0.007, 5.0, 140.0});
  TargetSettings t = ascent::testing::psi_target(1, StageField::duration, 10.0, 15.0);
  t.vary[0].path = "coast1.duration";
  t.at_stage_index = 1;
  t.goals[0].value = 0.5;
  m.targets = {t};
  return m;
}

TEST(FlightSolveMission, DurationTargetMovesLaterStagesInTime) {
  const MissionSettings m = duration_mission();
  std::vector<TrajectoryRow> rows;
  std::vector<TrialEvent> trials;
  SolveObservers obs;
  obs.on_trajectory = [&](const TrajectoryRow& r) { rows.push_back(r); };
  obs.on_trial = [&](const TrialEvent& e) { trials.push_back(e); };
  const Summary s = solve_mission(m, obs);
  ASSERT_TRUE(s.ok()) << s.reason;
  ASSERT_EQ(s.targets.size(), 1u);
  const double d = s.targets[0].values[0];
  EXPECT_GT(d, 10.0);
  EXPECT_LT(d, 20.0);

  ASSERT_EQ(s.stages.size(), 4u);
  EXPECT_EQ(s.stages[0].end.time_s, 120.0);
  EXPECT_EQ(s.stages[1].end.time_s, 120.0 + d);
  EXPECT_EQ(s.stages[2].end.time_s, (120.0 + d) + 150.0);
  ASSERT_TRUE(s.final.has_value());
  EXPECT_EQ(s.final->time_s, ((120.0 + d) + 150.0) + 10.0);

  // The trajectory: burn2 starts at 120 + D, and its tilt window counts from its own start
  // (alpha at stage time 15 s is alpha(-0.007, 5, 140) at tau = 10).
  std::size_t first_burn2 = rows.size();
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k].stage_index == 2) {
      first_burn2 = k;
      break;
    }
  ASSERT_LT(first_burn2 + 1, rows.size());
  EXPECT_EQ(rows[first_burn2].state.time_s, 120.0 + d);
  EXPECT_EQ(rows[first_burn2 + 1].state.time_s, (120.0 + d) + 15.0);
  EXPECT_EQ(rows[first_burn2 + 1].alpha_rad, tilt_alpha_rad(TiltSettings{-0.007, 5.0, 140.0}, 15.0));
  EXPECT_EQ(rows.back().state.time_s, s.final->time_s);

  // Converged value = last iterate; its residual = the final flight's goal residual, exactly.
  ASSERT_FALSE(s.targets[0].iterations.empty());
  EXPECT_EQ(trials.size(), s.targets[0].iterations.size());
  EXPECT_EQ(s.targets[0].values[0], s.targets[0].iterations.back().values[0]);
  EXPECT_EQ(s.targets[0].residuals[0], s.targets[0].iterations.back().residuals[0]);
  EXPECT_EQ(s.targets[0].residuals[0], s.stages[1].end.flight_path_angle_rad - 0.5);
  EXPECT_TRUE(s.targets[0].converged);
  EXPECT_LE(std::fabs(s.targets[0].residuals[0]), 1e-6);
}

MissionSettings run2_mission() {
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.006, 10.0, 25.0}, TiltSettings{-0.01, 5.0, 140.0});
  TargetSettings t = ascent::testing::psi_target(2, StageField::tilt_amplitude, -0.01, -0.008);
  t.vary[0].path = "burn2.tilt.amplitude";
  m.targets = {t};
  return m;
}

TEST(FlightSolveMission, ConvergedResidualIsTheFinalFlightsGoalResidualExactly) {
  const MissionSettings m = run2_mission();
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  const TargetResult& t = s.targets[0];
  ASSERT_TRUE(t.converged);
  EXPECT_EQ(t.values[0], t.iterations.back().values[0]);
  EXPECT_EQ(t.residuals[0], t.iterations.back().residuals[0]);
  ASSERT_TRUE(s.final.has_value());
  // Trials flew stages 2..3 from the state stored at burn2's start; the final flight flies 0..3
  // from launch: the same doubles.
  EXPECT_EQ(t.residuals[0], s.final->flight_path_angle_rad - 0.0);

  // The same, rebuilt by hand: the trial flight from the stored state with the converged value.
  std::vector<StageSettings> stages = m.stages;
  stages[2].tilt->amplitude_rad_s = t.values[0];
  const FlightPlan plan = make_flight_plan(m.environment, stages);
  const FlightOutcome stored = fly_stages(plan, 0, 1, launch_state(), NoFlightObserver{});
  const FlightOutcome trial = fly_stages(plan, 2, 3, stored.state, NoFlightObserver{});
  EXPECT_EQ(trial.state.flight_path_angle_rad, s.final->flight_path_angle_rad);
  EXPECT_EQ(trial.state.speed_m_s, s.final->speed_m_s);
  EXPECT_EQ(trial.state.altitude_m, s.final->altitude_m);
  EXPECT_EQ(trial.state.range_m, s.final->range_m);

  // Appendix D, Run 2: C = -7.034643e-3 (printed iterates -7.03695e-3, -7.03464e-3, -7.034643e-3).
  EXPECT_NEAR(t.values[0], -7.034643e-3, 3e-4 * 7.034643e-3);
  EXPECT_EQ(t.iterations[0].values[0], -0.01);
  EXPECT_EQ(t.iterations[1].values[0], -0.008);
}

// Trial values the loader would reject as written are out of range in a solve too, with the same
// rule: burn1 of 122 s ends 2 s * 2200 lb/s = 1995.81 kg lighter than coast1 begins (Run 1's
// masses meet exactly at 120 s), and burn1 without mass flow keeps its thrust from nothing.
// As a first guess such a value ends the solve (there is no good trial to step back toward); as a
// later trial it is stepped back from (solve/secant.h), and the failed trial keeps its reason.
TEST(Regression, TrialsWhoseMassGrowsAtStagingOrThrustHasNoMassFlowAreOutOfRange) {
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.0080677, 10.0, 25.0}, std::nullopt);
  m.targets = {ascent::testing::psi_target(0, StageField::duration, 122.0, 118.0)};
  Summary s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::parameter_out_of_range);
  EXPECT_NE(s.reason.find("coast1 begins with 61688.6 kg, 1995.81 kg more than burn1 ends with"), std::string::npos)
      << s.reason;
  m.targets = {ascent::testing::psi_target(0, StageField::mass_flow, 0.0, m.stages[0].mass_flow_kg_s)};
  s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::parameter_out_of_range);
  EXPECT_NE(s.reason.find("without mass flow"), std::string::npos) << s.reason;

  m.targets = {ascent::testing::psi_target(0, StageField::duration, 118.0, 122.0)};
  s = solve_mission(m);
  ASSERT_FALSE(s.targets.empty());
  ASSERT_GE(s.targets[0].iterations.size(), 2u);
  const auto& second = s.targets[0].iterations[1];
  EXPECT_EQ(second.values[0], 122.0);
  EXPECT_EQ(second.failure, Termination::parameter_out_of_range);
  EXPECT_NE(second.failure_reason.find("1995.81 kg more than burn1 ends with"), std::string::npos) << second.failure_reason;
}

}  // namespace
