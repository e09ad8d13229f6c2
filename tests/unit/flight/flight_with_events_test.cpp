// Flights with dopri5 and with rk4 split_at_events (flight/fly_with_events.h): the properties the
// solver and the outputs rely on, for every method.
//
// Where the reference values come from:
//  * bit-for-bit properties (a flight re-started from the state stored at a stage's start equals
//    the flight from launch; a BudgetedState flight's State equals a bare State flight's; split
//    RK4 without anything to split at is the plain mesh): the same code compared with ==;
//  * the report's vehicle (Table 6, Run 2 tilt windows), tests/regression/report_vehicle.h;
//  * the vertical drop in vacuum: radial motion in inverse-square gravity conserves
//    v^2/2 - K/r exactly, so the impact speed from y0 = 1000 m, v0 = 100 m/s straight down is
//    sqrt(v0^2 + 2K (1/R - 1/(R + y0)));
//  * the pitch-over: psi stays pi/2 bit for bit before it (Eq. 17 with cos psi = sin(0) = 0), and
//    is the given angle exactly right after it.
//
// Tolerances: == where the property is bitwise. The impact: the crossing is located to 1e-12
// relative in time on an interpolant of a step whose error is ~1e-12 (tolerance 1e-12), so the
// impact altitude is within ~1e-6 m of 0 (asserted: just below 0, above -1e-6 m) and the speed
// within 1e-9 relative (asserted 1e-8). The pitch-over altitude: landed to the same 1e-12 in time
// at ~45 m/s climb rate: asserted within 1e-6 m of 130 m.
#include <gtest/gtest.h>

#include <cmath>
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

template <class X>
struct Recorder {
  std::vector<Row>* rows;
  void operator()(std::size_t i, double stage_time, double time, const X& x) const {
    rows->push_back({i, stage_time, time, planar(x)});
  }
  static const State& planar(const State& x) { return x; }
  static const State& planar(const BudgetedState& x) { return x.state; }
};

void expect_bitwise(const State& a, const State& b) {
  EXPECT_EQ(a.speed_m_s, b.speed_m_s);
  EXPECT_EQ(a.flight_path_angle_rad, b.flight_path_angle_rad);
  EXPECT_EQ(a.altitude_m, b.altitude_m);
  EXPECT_EQ(a.range_m, b.range_m);
}

MissionSettings run2(IntegratorSettings integrator) {
  MissionSettings m =
      ascent::testing::report_mission(TiltSettings{-0.006, 10.0, 25.0}, TiltSettings{-0.007034643, 5.0, 140.0});
  m.integrator = integrator;
  return m;
}

IntegratorSettings dopri5(double tolerance, std::optional<double> output_step = std::nullopt) {
  IntegratorSettings s;
  s.method = IntegratorMethod::dopri5;
  s.tolerance = tolerance;
  s.output_step_s = output_step;
  return s;
}

IntegratorSettings split_rk4() {
  IntegratorSettings s;
  s.split_at_events = true;
  return s;
}

class EveryEventMethod : public ::testing::TestWithParam<IntegratorSettings> {};

TEST_P(EveryEventMethod, ReflightFromAStoredStateEqualsTheFlightFromLaunchBitForBit) {
  const MissionSettings m = run2(GetParam());
  const FlightPlan plan = make_flight_plan(m, m.stages);
  const FlightOutcome stored = fly_stages(plan, 0, 1, launch_state(), NoFlightObserver{});
  ASSERT_EQ(stored.termination, Termination::ok);
  std::vector<Row> resumed_rows, full_rows;
  const FlightOutcome resumed = fly_stages(plan, 2, 3, stored.state, Recorder<State>{&resumed_rows});
  const FlightOutcome full = fly_stages(plan, 0, 3, launch_state(), Recorder<State>{&full_rows});
  ASSERT_EQ(full.termination, Termination::ok);
  expect_bitwise(resumed.state, full.state);
  std::vector<Row> tail;
  for (const Row& r : full_rows)
    if (r.stage >= 2) tail.push_back(r);
  ASSERT_EQ(resumed_rows.size(), tail.size());
  for (std::size_t k = 0; k < tail.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(resumed_rows[k].time, tail[k].time);
    expect_bitwise(resumed_rows[k].state, tail[k].state);
  }
}

TEST_P(EveryEventMethod, TheBudgetedFlightHasTheBareFlightsStateBitForBit) {
  const MissionSettings m = run2(GetParam());
  const FlightPlan plan = make_flight_plan(m, m.stages);
  std::vector<Row> bare_rows, budgeted_rows;
  const FlightOutcome bare = fly_stages(plan, 0, 3, launch_state(), Recorder<State>{&bare_rows});
  BudgetedState end;
  const FlightOutcome budgeted =
      fly_stages(plan, 0, 3, BudgetedState{launch_state(), {}}, Recorder<BudgetedState>{&budgeted_rows}, &end);
  expect_bitwise(bare.state, budgeted.state);
  expect_bitwise(end.state, budgeted.state);
  ASSERT_EQ(bare_rows.size(), budgeted_rows.size());
  for (std::size_t k = 0; k < bare_rows.size(); ++k) expect_bitwise(bare_rows[k].state, budgeted_rows[k].state);
  EXPECT_EQ(bare.counts.rhs_evaluations, budgeted.counts.rhs_evaluations);
  // The budget closes: ideal - losses = speed gained, to the integration error.
  const LossIntegrals& l = end.losses;
  const double gained = l.ideal_m_s - l.gravity_m_s - l.drag_m_s - l.steering_m_s - l.back_pressure_m_s;
  EXPECT_NEAR(gained, end.state.speed_m_s, 1e-3);
}

TEST_P(EveryEventMethod, RowsStartEachStageAndEndOnItsDuration) {
  const MissionSettings m = run2(GetParam());
  std::vector<Row> rows;
  fly_stages(make_flight_plan(m, m.stages), 0, 3, launch_state(), Recorder<State>{&rows});
  double previous = -1.0;
  std::size_t stage = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    if (k == 0 || r.stage != stage) {
      EXPECT_EQ(r.stage_time, 0.0) << k;  // a stage's first row is its start
      if (k > 0) {
        EXPECT_EQ(rows[k - 1].stage_time, m.stages[stage].duration_s) << k;  // the one before, its end
      }
      stage = r.stage;
    } else {
      EXPECT_GT(r.time, previous) << k;  // strictly increasing inside a stage
    }
    previous = r.time;
  }
  EXPECT_EQ(rows.back().time, 290.0);
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryEventMethod,
                         ::testing::Values(split_rk4(), dopri5(1e-6), dopri5(1e-10), dopri5(1e-10, 1.0)));

TEST(FlightWithEvents, SplitRk4WithNothingToSplitAtIsThePlainMeshBitForBit) {
  // Vacuum, no aerodynamics, no tilt: no known times inside a stage, no state events crossed.
  // Thrust ratio 1, so that the launch thrust is the same either way (T_vac / 1 = Eq. (6) at
  // p = 0; split RK4 takes the latter, physics/forces.h StageModel::listing_launch_thrust).
  MissionSettings m = ascent::testing::report_mission(std::nullopt, std::nullopt);
  m.environment.atmosphere = AtmosphereModel::vacuum;
  m.environment.aerodynamics = AerodynamicsModel::none;
  for (StageSettings& s : m.stages) s.thrust_ratio = 1.0;
  std::vector<Row> plain_rows, split_rows;
  const FlightOutcome plain = fly_stages(make_flight_plan(m, m.stages), 0, 3, launch_state(), Recorder<State>{&plain_rows});
  m.integrator = split_rk4();
  const FlightOutcome split = fly_stages(make_flight_plan(m, m.stages), 0, 3, launch_state(), Recorder<State>{&split_rows});
  expect_bitwise(plain.state, split.state);
  ASSERT_EQ(plain_rows.size(), split_rows.size());
  for (std::size_t k = 0; k < plain_rows.size(); ++k) {
    EXPECT_EQ(plain_rows[k].time, split_rows[k].time);
    expect_bitwise(plain_rows[k].state, split_rows[k].state);
  }
  EXPECT_EQ(plain.counts.rhs_evaluations, split.counts.rhs_evaluations);
}

// In vacuum the report's mesh launches with Eq. (6) at p(0) = 0, the vacuum thrust, and not
// with the listing's T_vac / x, 13 % short for the whole first step (physics/forces.h): with the
// report's thrust ratios and nothing to split at, it is then the split mesh bit for bit. Before,
// Problem 3 in vacuum with its tilt windows on mesh points (burn1 400 steps of 0.3 s, window 9.9
// to 35.1 s; burn2 500 steps, window 5.1 to 144.9 s) ended burn2 0.35 km below dopri5.
TEST(Regression, ReportMeshInVacuumLaunchesWithTheVacuumThrust) {
  MissionSettings m = ascent::testing::report_mission(std::nullopt, std::nullopt);
  m.environment.atmosphere = AtmosphereModel::vacuum;
  m.environment.aerodynamics = AerodynamicsModel::none;
  ASSERT_EQ(m.stages[0].thrust_ratio, 1.15);
  const FlightOutcome plain = fly_stages(make_flight_plan(m, m.stages), 0, 3, launch_state(), NoFlightObserver{});
  m.integrator = split_rk4();
  const FlightOutcome split = fly_stages(make_flight_plan(m, m.stages), 0, 3, launch_state(), NoFlightObserver{});
  expect_bitwise(plain.state, split.state);
}

TEST(FlightWithEvents, OutputStepPutsRowsOnTheGrid) {
  const MissionSettings m = run2(dopri5(1e-10, 2.5));
  std::vector<Row> rows;
  fly_stages(make_flight_plan(m, m.stages), 0, 3, launch_state(), Recorder<State>{&rows});
  for (const Row& r : rows) {
    const bool boundary = r.stage_time == 0.0 || r.stage_time == m.stages[r.stage].duration_s;
    if (!boundary) {
      EXPECT_EQ(std::fmod(r.time, 2.5), 0.0) << r.time;
    }
  }
  // 290 s at 2.5 s: 116 grid points, less those on the stage boundaries 120, 130 and 280 s (and
  // 290), plus each stage's start and end.
  EXPECT_EQ(rows.size(), 115u - 3u + 8u);
}

TEST(FlightWithEvents, GroundImpactIsLocatedOnTheCrossing) {
  EnvironmentSettings vacuum;
  vacuum.atmosphere = AtmosphereModel::vacuum;
  vacuum.aerodynamics = AerodynamicsModel::none;
  StageSettings coast;
  coast.id = "coast";
  coast.duration_s = 100.0;
  coast.intervals = 10;
  coast.initial_mass_kg = 1000.0;
  coast.diameter_m = 1.0;
  for (const IntegratorSettings& integrator : {dopri5(1e-12), split_rk4()}) {
    FlightPlan plan = make_flight_plan(vacuum, {coast});
    plan.integrator = integrator;
    const FlightOutcome o = fly_stages(plan, 0, 0, State{100.0, -M_PI / 2.0, 1000.0, 0.0}, NoFlightObserver{});
    ASSERT_EQ(o.termination, Termination::ground_impact);
    EXPECT_LT(o.state.altitude_m, 0.0);
    EXPECT_GT(o.state.altitude_m, -1e-6);
    const double k = vacuum.gravitational_parameter_m3_s2, r = vacuum.earth_radius_m;
    const double v_exact = std::sqrt(100.0 * 100.0 + 2.0 * k * (1.0 / r - 1.0 / (r + 1000.0)));
    EXPECT_NEAR(o.state.speed_m_s, v_exact, integrator.method == IntegratorMethod::dopri5 ? 1e-8 * v_exact : 1e-6 * v_exact);
    EXPECT_NEAR(o.time_s, 0.0 + (v_exact - 100.0) / 9.8, 0.1);  // about 7.4 s at ~g
  }
}

TEST(FlightWithEvents, PitchOverAtAnAltitudeSetsTheAngleOnceAfterAnExactlyVerticalRise) {
  MissionSettings m = run2(dopri5(1e-12));
  m.stages[0].tilt.reset();
  m.stages[2].tilt.reset();
  for (const bool adaptive : {true, false}) {
    PitchOverSettings p;
    p.altitude_m = 130.0;
    p.flight_path_angle_rad = 89.85 * M_PI / 180.0;
    m.launch.pitch_over = p;
    m.integrator = adaptive ? dopri5(1e-12) : split_rk4();
    std::vector<Row> rows;
    const FlightOutcome o = fly_stages(make_flight_plan(m, m.stages), 0, 3, launch_state(), Recorder<State>{&rows});
    ASSERT_EQ(o.termination, Termination::ok);
    std::size_t kick = rows.size();
    for (std::size_t k = 0; k < rows.size() && kick == rows.size(); ++k)
      if (rows[k].state.flight_path_angle_rad != M_PI / 2.0) kick = k;
    ASSERT_LT(kick, rows.size());
    ASSERT_GT(kick, 0u);
    // The row before the kick is the same point before it: vertical, at 130 m.
    EXPECT_EQ(rows[kick - 1].time, rows[kick].time);
    EXPECT_EQ(rows[kick - 1].state.flight_path_angle_rad, M_PI / 2.0);
    EXPECT_EQ(rows[kick].state.flight_path_angle_rad, p.flight_path_angle_rad);
    EXPECT_NEAR(rows[kick].state.altitude_m, 130.0, 1e-6);
    for (std::size_t k = 0; k < kick; ++k) EXPECT_EQ(rows[k].state.range_m, 0.0);
    // Once only: after the kick the angle only moves by the turn (no second jump to 89.85 deg).
    EXPECT_LT(o.state.flight_path_angle_rad, p.flight_path_angle_rad);
  }
}

TEST(FlightWithEvents, PitchOverAtATimeOnEveryMethod) {
  MissionSettings m = run2(IntegratorSettings{});
  m.stages[0].tilt.reset();
  m.stages[2].tilt.reset();
  PitchOverSettings p;
  p.time_s = 4.0;  // between the report mesh's 3 s and 6 s
  p.flight_path_angle_rad = 1.5;
  m.launch.pitch_over = p;
  for (const IntegratorSettings& integrator : {IntegratorSettings{}, split_rk4(), dopri5(1e-10)}) {
    m.integrator = integrator;
    std::vector<Row> rows;
    fly_stages(make_flight_plan(m, m.stages), 0, 3, launch_state(), Recorder<State>{&rows});
    double kick_time = -1.0;
    for (std::size_t k = 1; k < rows.size() && kick_time < 0.0; ++k)
      if (rows[k].state.flight_path_angle_rad == 1.5) kick_time = rows[k].time;
    // The plain mesh can only pitch over at a mesh point (the first at or after 4 s); the others
    // exactly at 4 s.
    EXPECT_EQ(kick_time, integrator.method == IntegratorMethod::rk4 && !integrator.split_at_events ? 6.0 : 4.0);
  }
}

}  // namespace
