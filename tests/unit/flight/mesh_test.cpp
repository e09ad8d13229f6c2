// The mesh the observer of fly_stages sees: each stage's start (stage time 0), then one row per
// RK4 step (h = TBD / NI), the last one exactly at the stage's duration; a boundary between
// stages is seen twice (the end of one stage, the start of the next) with the same state.
//
// Where the reference values come from: the report's vehicle (Table 6): durations 120, 10, 150,
// 10 s with 40, 10, 10, 10 intervals, so h = 3, 1, 15, 1 s, start times 0, 120, 130, 280 s and
// (40+1) + (10+1) + (10+1) + (10+1) = 74 rows. The first row after launch is checked against
// Appendix D's converged Run 1 mesh (t = 3 s: v 0.01349 km/s, y 0.02006 km; the tilt starts at
// 10 s, so C does not matter yet), printed to 4 digits from single precision: 5e-4 relative.
//
// Tolerances: mesh times and row counts are exact (j * h is exact for these h), so ==; the state
// seen twice at a boundary is the same double, so ==.

#include <gtest/gtest.h>

#include <vector>

#include "../../regression/report_vehicle.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"

namespace {

using namespace ascent;

struct Row {
  std::size_t stage;
  double stage_time, time;
  State state;
};

std::vector<Row> fly_report(FlightOutcome* outcome = nullptr) {
  const MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.0080677, 10.0, 25.0}, std::nullopt);
  const FlightPlan plan = make_flight_plan(m.environment, m.stages);
  std::vector<Row> rows;
  const FlightOutcome o = fly_stages(plan, 0, 3, launch_state(), [&](std::size_t i, double st, double t, const State& s) {
    rows.push_back({i, st, t, s});
  });
  if (outcome) *outcome = o;
  return rows;
}

TEST(FlightMesh, StartThenOneRowPerStep) {
  FlightOutcome outcome;
  const std::vector<Row> rows = fly_report(&outcome);
  ASSERT_EQ(outcome.termination, Termination::ok);
  ASSERT_EQ(rows.size(), 74u);

  const double start[] = {0.0, 120.0, 130.0, 280.0};
  const double h[] = {3.0, 1.0, 15.0, 1.0};
  const int n[] = {40, 10, 10, 10};
  std::size_t k = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    for (int j = 0; j <= n[i]; ++j, ++k) {
      SCOPED_TRACE(k);
      EXPECT_EQ(rows[k].stage, i);
      EXPECT_EQ(rows[k].stage_time, j * h[i]);
      EXPECT_EQ(rows[k].time, start[i] + j * h[i]);
    }
  }
  EXPECT_EQ(outcome.time_s, 290.0);
  EXPECT_EQ(outcome.stage_index, 3u);
  EXPECT_EQ(outcome.state.speed_m_s, rows.back().state.speed_m_s);
  EXPECT_EQ(outcome.state.altitude_m, rows.back().state.altitude_m);
}

TEST(FlightMesh, LaunchRowIsTheLaunchState) {
  const std::vector<Row> rows = fly_report();
  EXPECT_EQ(rows[0].time, 0.0);
  EXPECT_EQ(rows[0].state.speed_m_s, 0.0);
  EXPECT_EQ(rows[0].state.flight_path_angle_rad, M_PI / 2.0);
  EXPECT_EQ(rows[0].state.altitude_m, 0.0);
  EXPECT_EQ(rows[0].state.range_m, 0.0);
}

TEST(FlightMesh, BoundaryIsSeenTwiceWithTheSameState) {
  const std::vector<Row> rows = fly_report();
  int boundaries = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].stage == rows[k - 1].stage) continue;
    ++boundaries;
    SCOPED_TRACE(rows[k].time);
    EXPECT_EQ(rows[k].stage, rows[k - 1].stage + 1);
    EXPECT_EQ(rows[k].stage_time, 0.0);
    EXPECT_EQ(rows[k].time, rows[k - 1].time);
    EXPECT_EQ(rows[k].state.speed_m_s, rows[k - 1].state.speed_m_s);
    EXPECT_EQ(rows[k].state.flight_path_angle_rad, rows[k - 1].state.flight_path_angle_rad);
    EXPECT_EQ(rows[k].state.altitude_m, rows[k - 1].state.altitude_m);
    EXPECT_EQ(rows[k].state.range_m, rows[k - 1].state.range_m);
  }
  EXPECT_EQ(boundaries, 3);
}

TEST(FlightMesh, FirstStepAgreesWithAppendixD) {
  const std::vector<Row> rows = fly_report();
  ASSERT_EQ(rows[1].time, 3.0);
  EXPECT_NEAR(rows[1].state.speed_m_s, 13.49, 5e-4 * 13.49);
  EXPECT_NEAR(rows[1].state.altitude_m, 20.06, 5e-4 * 20.06);
  // Still vertical: the sin(pi/2 - psi) form keeps the turn rate exactly 0 until the tilt.
  EXPECT_EQ(rows[1].state.flight_path_angle_rad, M_PI / 2.0);
  EXPECT_EQ(rows[1].state.range_m, 0.0);
  // ... through the last mesh point before the window: the step 9 -> 12 s samples alpha(10.5).
  for (const Row& r : rows) {
    if (r.time > 9.0) break;
    EXPECT_EQ(r.state.flight_path_angle_rad, M_PI / 2.0) << r.time;
    EXPECT_EQ(r.state.range_m, 0.0) << r.time;
  }
  EXPECT_LT(rows[4].state.flight_path_angle_rad, M_PI / 2.0);  // t = 12 s, tilting (C < 0)
}

// Problem 1's vehicle (Run 1's first guess, C = -0.001) with a 2000 s first coast on 5 s steps
// falls back into the ground during the coast. The mesh used to report the first mesh point below
// it (560 s, altitude -1.97 km); the step is now landed on altitude 0 (flight/mesh_landing.h).
// Reference: dopri5 at 1e-12 puts the impact at 558.984 s at 1917.49 m/s. The mesh does not end
// its steps on the atmosphere's layer edges, so it keeps its own error on the way down: measured
// 558.938 s and 1918.19 m/s (0.05 s, 0.7 m/s); asserted 0.1 s and 2 m/s. The altitude: the
// crossing is located to 1e-12 in time, so within 1e-6 m of 0.
TEST(Regression, MeshGroundImpactIsLocatedAtAltitudeZero) {
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.001, 10.0, 25.0}, std::nullopt);
  m.stages[1].duration_s = 2000.0;
  m.stages[1].intervals = 400;
  std::vector<double> row_times;
  const FlightOutcome o = fly_stages(make_flight_plan(m, m.stages), 0, 1, launch_state(),
                                     [&](std::size_t, double, double t, const State&) { row_times.push_back(t); });
  ASSERT_EQ(o.termination, Termination::ground_impact);
  EXPECT_EQ(o.stage_index, 1u);
  EXPECT_LE(o.state.altitude_m, 0.0);
  EXPECT_GT(o.state.altitude_m, -1e-6);
  EXPECT_NEAR(o.time_s, 558.984, 0.1);
  EXPECT_NEAR(o.state.speed_m_s, 1917.49, 2.0);
  EXPECT_LT(row_times.back(), o.time_s);  // the last row is the last mesh point above ground
}

}  // namespace
