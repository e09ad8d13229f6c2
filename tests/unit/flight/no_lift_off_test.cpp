// No lift-off (flight/lift_off.h): from rest on the ground a vehicle whose thrust does not beat its
// weight stops before its first step, instead of sinking into the ground or sitting on the pad.
//
// Reference values by hand, from Eq. (16) at v = 0 (drag is zero at rest):
//  * the report's first burn (400000 lb, 665000 lbf vacuum, x = 1.15) with 300000 lbf instead:
//    sea-level thrust 300000 * 4.4482216 / 1.15 = 1.1604e6 N against a weight of
//    181437 kg * 3.986012e14 / 6378145^2 m/s^2 = 1.7778e6 N: no lift-off (the loader's
//    thrust-below-weight fixture has the same numbers);
//  * with 665000 lbf: 2.572e6 N > 1.7778e6 N, it lifts off (Appendix D).
// Times are == (the flight stops at the stage's start, t = 0); stages and statuses are exact.
#include <gtest/gtest.h>

#include "../../regression/report_vehicle.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "solve/solve_mission.h"

namespace {

using namespace ascent;

constexpr double kNewtonsPerLbf = 4.4482216152605;

TEST(NoLiftOff, ThrustBelowWeightStopsBeforeTheFirstStep) {
  MissionSettings m = ascent::testing::report_mission(std::nullopt, std::nullopt);
  m.stages[0].vacuum_thrust_n = 300000 * kNewtonsPerLbf;
  std::size_t rows = 0;
  const FlightOutcome o = fly_stages(make_flight_plan(m.environment, m.stages), 0, 3, launch_state(),
                                     [&](std::size_t, double, double, const State&) { ++rows; });
  EXPECT_EQ(o.termination, Termination::no_lift_off);
  EXPECT_EQ(o.stage_index, 0u);
  EXPECT_EQ(o.time_s, 0.0);
  EXPECT_EQ(rows, 0u);
  EXPECT_EQ(o.state.altitude_m, 0.0);
}

TEST(NoLiftOff, OnlyAtRestOnTheGround) {
  MissionSettings m = ascent::testing::report_mission(std::nullopt, std::nullopt);
  const FlightPlan plan = make_flight_plan(m.environment, m.stages);
  // The report's vehicle lifts off.
  EXPECT_EQ(fly_stages(plan, 0, 3, launch_state(), NoFlightObserver{}).termination, Termination::ok);
  // A coast is no lift-off only on the pad: in flight, thrust below weight is normal.
  State moving = launch_state();
  moving.speed_m_s = 1000.0;
  moving.altitude_m = 50000.0;
  EXPECT_NE(fly_stages(plan, 1, 1, moving, NoFlightObserver{}).termination, Termination::no_lift_off);
}

TEST(NoLiftOff, ATrialBelowWeightFailsTheSolveWithItsOwnTermination) {
  // The first guess: there is no good trial to step back toward (solve/secant.h).
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.008, 10, 25}, std::nullopt);
  m.targets = {ascent::testing::psi_target(0, StageField::vacuum_thrust, 300000 * kNewtonsPerLbf, 665000 * kNewtonsPerLbf)};
  const Summary s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::no_lift_off);
  ASSERT_TRUE(s.failed_stage.has_value());
  EXPECT_EQ(*s.failed_stage, "burn1");
  ASSERT_TRUE(s.failed_time_s.has_value());
  EXPECT_EQ(*s.failed_time_s, 0.0);
  ASSERT_EQ(s.targets.size(), 1u);
  ASSERT_EQ(s.targets[0].iterations.size(), 1u);  // the first guess did not lift off
  ASSERT_TRUE(s.targets[0].iterations[0].failure.has_value());
  EXPECT_EQ(*s.targets[0].iterations[0].failure, Termination::no_lift_off);
  EXPECT_NE(s.reason.find("no lift-off"), std::string::npos) << s.reason;
}

TEST(NoLiftOff, ASecondGuessBelowWeightIsSteppedBackFrom) {
  // Halfway back toward the first guess, (665000 + 300000)/2 = 482500 lbf: 1.866e6 N at sea
  // level, above the weight of 1.7778e6 N, so it lifts off (and, tilted at -0.008 rad/s on so
  // little thrust, comes down in burn1: the steps back go on from there).
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.008, 10, 25}, std::nullopt);
  m.targets = {ascent::testing::psi_target(0, StageField::vacuum_thrust, 665000 * kNewtonsPerLbf, 300000 * kNewtonsPerLbf)};
  const Summary s = solve_mission(m);
  ASSERT_EQ(s.targets.size(), 1u);
  const std::vector<TargetIterate>& it = s.targets[0].iterations;
  ASSERT_GE(it.size(), 3u);
  ASSERT_TRUE(it[1].failure.has_value());
  EXPECT_EQ(*it[1].failure, Termination::no_lift_off);
  EXPECT_NE(it[1].failure_reason.find("no lift-off"), std::string::npos) << it[1].failure_reason;
  EXPECT_DOUBLE_EQ(it[2].values[0], 482500 * kNewtonsPerLbf);
  EXPECT_TRUE(!it[2].failure || *it[2].failure != Termination::no_lift_off) << it[2].failure_reason;
}

}  // namespace
