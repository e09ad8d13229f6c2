// Flights that stop early (fly_stages): ground impact and mass exhausted, each reporting the
// stage index, the time from launch and the state; and the same through solve_mission's summary.
//
// Where the reference values come from (by hand):
//  * Ground impact: a vacuum coast from v = 100 m/s, psi = -0.5 rad, y = 1000 m, as two stages of
//    motion (5 s in 5 steps, then 100 s in 100 steps). Over 11 s the flat-Earth projectile
//    y(t) = 1000 + (100 sin(-0.5)) t - g t^2 / 2, g = 3.986012e14 / 6379145^2 = 9.79521 m/s^2,
//    gives y(10) = 1000 - 479.43 - 489.76 = +30.8 m and y(11) = 1000 - 527.37 - 592.61 = -119.98 m.
//    Curvature (v_x^2 / r = 1.2e-3 m/s^2) and the rise of g towards the ground (+1.5e-3 m/s^2 on
//    average) move y(11) by < 0.2 m, and RK4 with h = 1 s is exact to far better on this smooth
//    path: so the impact lies in the step ending at flight time 11 s (stage 1, stage time 6), and
//    the flight reports the state located in it at y = 0 (flight/mesh_landing.h): the projectile
//    reaches 0 at t = (-47.943 + sqrt(47.943^2 + 2 g 1000)) / g = 10.2098 s, and energy
//    (v^2/2 - K/r, conserved in vacuum) gives the speed there, sqrt(100^2 + 2K (1/R - 1/(R + 1000)))
//    = 172.0276 m/s.
//  * Mass exhausted: a burn of M0 = 1000 kg, Mdot = 3 kg/s, 400 s in 40 steps, after a 7 s coast:
//    burnout at M0 / Mdot = 333.33 s into the stage, i.e. at 7 + 1000/3 s from launch; the flight
//    stops before the step 330 -> 340 s (whose end would need the mass at 340 s, negative), and
//    reports the last good mesh point, stage time 330 s. A burn that empties exactly at its end
//    (Mdot = 2.5 kg/s, 400 s) is exhausted too: the last step would evaluate M = 0.
//  * The report's vehicle with burn2 stretched to 200 s: 120000 lb at 700 lb/s runs out 171.43 s
//    into burn2, which starts at 130 s.
// Tolerances: times are == (the burnout time is the same quotient M0 / Mdot, and the start times
// are sums of whole seconds); the impact time to 0.01 s (the flat-Earth approximation's 0.2 m at
// 148 m/s descent is 1.4e-3 s), the speed to 1e-3 m/s (energy is exact; RK4 on 1 s steps and the
// located crossing keep it to ~1e-6), the altitude within 1e-6 m of 0.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../../regression/report_vehicle.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace {

using namespace ascent;

EnvironmentSettings vacuum() {
  EnvironmentSettings env;
  env.atmosphere = AtmosphereModel::vacuum;
  env.aerodynamics = AerodynamicsModel::none;
  return env;
}

StageSettings stage(const char* id, double duration, int intervals, double mass = 1000.0, double flow = 0.0,
                    double thrust = 0.0) {
  StageSettings s;
  s.id = id;
  s.duration_s = duration;
  s.intervals = intervals;
  s.initial_mass_kg = mass;
  s.mass_flow_kg_s = flow;
  s.vacuum_thrust_n = thrust;
  s.thrust_ratio = 1.0;
  s.diameter_m = 1.0;
  return s;
}

struct Row {
  std::size_t stage;
  double stage_time, time;
  State state;
};

TEST(FlightFailure, GroundImpactReportsStageTimeAndTheStateAtTheGround) {
  const FlightPlan plan = make_flight_plan(vacuum(), {stage("coast_a", 5.0, 5), stage("coast_b", 100.0, 100)});
  std::vector<Row> rows;
  const FlightOutcome o = fly_stages(plan, 0, 1, State{100.0, -0.5, 1000.0, 0.0},
                                     [&](std::size_t i, double st, double t, const State& s) {
                                       rows.push_back({i, st, t, s});
                                     });
  EXPECT_EQ(o.termination, Termination::ground_impact);
  EXPECT_EQ(o.stage_index, 1u);
  EXPECT_NEAR(o.time_s, 10.2098, 0.01);
  EXPECT_LE(o.state.altitude_m, 0.0);
  EXPECT_GT(o.state.altitude_m, -1e-6);
  const EnvironmentSettings env = vacuum();
  const double k = env.gravitational_parameter_m3_s2, r = env.earth_radius_m;
  EXPECT_NEAR(o.state.speed_m_s, std::sqrt(100.0 * 100.0 + 2.0 * k * (1.0 / r - 1.0 / (r + 1000.0))), 1e-3);
  // The observer saw stage 0 (6 rows) and stage 1 up to stage time 5 s (6 rows), all above ground.
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows.back().stage, 1u);
  EXPECT_EQ(rows.back().time, 10.0);
  EXPECT_NEAR(rows.back().state.altitude_m, 30.8, 0.5);
  for (const Row& r : rows) EXPECT_GE(r.state.altitude_m, 0.0);
}

TEST(FlightFailure, MassExhaustedAtTheExactBurnoutTime) {
  const FlightPlan plan =
      make_flight_plan(vacuum(), {stage("coast", 7.0, 7), stage("burn", 400.0, 40, 1000.0, 3.0, 100.0)});
  std::vector<Row> rows;
  const FlightOutcome o = fly_stages(plan, 0, 1, State{7800.0, 0.0, 300000.0, 0.0},
                                     [&](std::size_t i, double st, double t, const State& s) {
                                       rows.push_back({i, st, t, s});
                                     });
  EXPECT_EQ(o.termination, Termination::mass_exhausted);
  EXPECT_EQ(o.stage_index, 1u);
  EXPECT_EQ(o.time_s, 7.0 + 1000.0 / 3.0);
  // The last good mesh point: stage time 330 s, also the last row observed (8 + 1 + 33 rows).
  ASSERT_EQ(rows.size(), 42u);
  EXPECT_EQ(rows.back().stage_time, 330.0);
  EXPECT_EQ(o.state.speed_m_s, rows.back().state.speed_m_s);
  EXPECT_EQ(o.state.altitude_m, rows.back().state.altitude_m);
  EXPECT_TRUE(is_finite(o.state));
}

TEST(FlightFailure, MassReachingZeroExactlyAtStageEndIsExhausted) {
  const FlightPlan plan = make_flight_plan(vacuum(), {stage("burn", 400.0, 40, 1000.0, 2.5, 100.0)});
  const FlightOutcome o = fly_stages(plan, 0, 0, State{7800.0, 0.0, 300000.0, 0.0}, NoFlightObserver{});
  EXPECT_EQ(o.termination, Termination::mass_exhausted);
  EXPECT_EQ(o.time_s, 400.0);
  // Just short of empty is fine: 1000 - 2.49 * 400 = 4 kg left.
  const FlightPlan ok = make_flight_plan(vacuum(), {stage("burn", 400.0, 40, 1000.0, 2.49, 100.0)});
  EXPECT_EQ(fly_stages(ok, 0, 0, State{7800.0, 0.0, 300000.0, 0.0}, NoFlightObserver{}).termination, Termination::ok);
}

TEST(FlightFailure, SolveMissionReportsTheFailedStageAndTime) {
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.006, 10.0, 25.0}, std::nullopt);
  m.stages[2].duration_s = 200.0;
  const Summary s = solve_mission(m);
  EXPECT_EQ(s.termination, Termination::mass_exhausted);
  ASSERT_TRUE(s.failed_stage.has_value());
  EXPECT_EQ(*s.failed_stage, "burn2");
  ASSERT_TRUE(s.failed_time_s.has_value());
  EXPECT_EQ(*s.failed_time_s, 130.0 + m.stages[2].initial_mass_kg / m.stages[2].mass_flow_kg_s);
  EXPECT_NEAR(*s.failed_time_s, 130.0 + 1200.0 / 7.0, 1e-12);  // 301.43 s
  // The wording of `reason` belongs to the output layer; only that it is there is asserted here.
  EXPECT_FALSE(s.reason.empty());
  EXPECT_FALSE(s.final.has_value());
}

}  // namespace

// Fuzz finding (CI's fuzz pass, a Problem 4 with burn2's tilt at -0.0605 rad/s and burn1 on 24
// steps): a wild secant trial flew coast2 at speeds of 1e34 m/s just below the ground, and every
// estimate of the ground crossing in an RK4 step fell short, so the step crept on in ever smaller
// pieces for minutes. A step now gives up after Rk4EventStepper::max_pieces pieces: the trial
// fails (integration_failed), the target steps back as from any failed trial, and the solve ends.
TEST(Regression, RkEventStepCreptOnAWildTrial) {
  const MissionSettings m = load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-4.yaml",
                                              {parse_override("burn1.intervals=24"),
                                               parse_override("burn2.tilt.amplitude=-0.0605")});
  const Summary s = solve_mission(m);  // returned at all: before the fix this call did not end
  bool integration_failed = false;
  for (const TargetResult& t : s.targets)
    for (const TargetIterate& it : t.iterations)
      integration_failed = integration_failed || it.failure == Termination::integration_failed;
  EXPECT_TRUE(integration_failed) << "a trial gave up on its step";
  EXPECT_EQ(s.termination, Termination::goal_missed) << s.reason;
}
