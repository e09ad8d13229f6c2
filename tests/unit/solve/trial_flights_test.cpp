// TrialFlights (solve/trial_flights.h) and rewrite_stages/same_stages (flight/flight_plan.h):
// the plan a solve rewrites in place per trial flies what a freshly made plan flies, and the
// final flight takes a trial's stage ends only when that trial was the very same flight.
//
// Where the reference values come from: no hand numbers; the reference is the plain path the
// solver took before, make_flight_plan and fly_stages with an observer recording each stage's end,
// compared with == on every double (the Table 6 vehicle of the report, tests/regression/
// report_vehicle.h, with Run 1's converged tilt amplitude, -8.0677e-3 rad/s, Appendix D).
//
// Tolerances: none (==). A final flight taken from a trial is only right if it is that flight bit
// for bit; the contract requires sweep rows equal to `solve --set` runs exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "../../regression/report_vehicle.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "solve/solve_mission.h"
#include "solve/trial_flights.h"

namespace {

using namespace ascent;

MissionSettings run1() { return ascent::testing::report_mission(TiltSettings{-8.0677e-3, 10.0, 25.0}, std::nullopt); }

std::vector<StateRecord> stage_ends_by_a_fresh_plan(const MissionSettings& m, const std::vector<StageSettings>& stages) {
  const FlightPlan plan = make_flight_plan(m, stages);
  std::vector<StateRecord> ends(stages.size());
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const State& x) {
    ends[i] = state_record(plan, i, stage_time_s, time_s, x);
  };
  EXPECT_EQ(fly_stages(plan, 0, stages.size() - 1, launch_state(), observe).termination, Termination::ok);
  return ends;
}

void expect_same(const StateRecord& a, const StateRecord& b) {
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.speed_m_s, b.speed_m_s);
  EXPECT_EQ(a.flight_path_angle_rad, b.flight_path_angle_rad);
  EXPECT_EQ(a.altitude_m, b.altitude_m);
  EXPECT_EQ(a.range_m, b.range_m);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
}

TEST(FlightPlanRewrite, RewrittenStagesEqualAFreshPlanOfTheSameStages) {
  const MissionSettings m = run1();
  FlightPlan plan = make_flight_plan(m, m.stages);
  std::vector<StageSettings> changed = m.stages;
  changed[0].duration_s = 119.5;  // moves every later stage's start
  changed[0].tilt->amplitude_rad_s = -0.005;
  rewrite_stages(plan, changed);
  EXPECT_TRUE(same_stages(plan.stages, make_flight_plan(m, changed).stages));
  EXPECT_FALSE(same_stages(plan.stages, make_flight_plan(m, m.stages).stages));
  changed.pop_back();
  EXPECT_THROW(rewrite_stages(plan, changed), std::invalid_argument);
}

TEST(FlightPlanRewrite, SameStagesTellsMinusZeroFromZero) {
  // The only doubles == calls equal that can fly differently: a flight-equality test must not.
  const MissionSettings m = run1();
  std::vector<StageSettings> plus = m.stages, minus = m.stages;
  plus[0].tilt->amplitude_rad_s = 0.0;
  minus[0].tilt->amplitude_rad_s = -0.0;
  EXPECT_FALSE(same_stages(make_flight_plan(m, plus).stages, make_flight_plan(m, minus).stages));
}

TEST(TrialFlights, ATrialFlownWithARewrittenPlanEqualsOneWithAFreshPlan) {
  const MissionSettings m = run1();
  TrialFlights flights(m, m.stages);
  std::vector<StageSettings> stages = m.stages;
  for (double amplitude : {-0.001, -0.005, -8.0677e-3}) {
    stages[0].tilt->amplitude_rad_s = amplitude;
    const FlightOutcome trial = flights.fly(stages, 0, 2, FlightStart{});
    const FlightOutcome fresh = fly_stages(make_flight_plan(m, stages), 0, 2, launch_state(), NoFlightObserver{});
    ASSERT_EQ(trial.termination, Termination::ok);
    EXPECT_EQ(trial.state.flight_path_angle_rad, fresh.state.flight_path_angle_rad);
    EXPECT_EQ(trial.state.altitude_m, fresh.state.altitude_m);
    EXPECT_EQ(trial.time_s, fresh.time_s);
  }
}

TEST(TrialFlights, TheFinalFlightTakesTheLastTrialWhenItWasThatFlight) {
  const MissionSettings m = run1();
  TrialFlights flights(m, m.stages);
  std::vector<StageSettings> stages = m.stages;
  stages[0].tilt->amplitude_rad_s = -0.005;
  ASSERT_EQ(flights.fly(stages, 0, stages.size() - 1, FlightStart{}).termination, Termination::ok);
  const std::vector<StateRecord>* kept = flights.stage_ends_from_launch(stages);
  ASSERT_NE(kept, nullptr);
  const std::vector<StateRecord> flown = stage_ends_by_a_fresh_plan(m, stages);
  ASSERT_EQ(kept->size(), flown.size());
  for (std::size_t i = 0; i < flown.size(); ++i) expect_same((*kept)[i], flown[i]);
}

TEST(TrialFlights, TheFinalFlightIsFlownAgainWhenTheLastTrialWasAnother) {
  const MissionSettings m = run1();
  TrialFlights flights(m, m.stages);
  std::vector<StageSettings> stages = m.stages;
  ASSERT_EQ(flights.fly(stages, 0, stages.size() - 1, FlightStart{}).termination, Termination::ok);

  std::vector<StageSettings> other = stages;
  other[0].tilt->amplitude_rad_s = std::nextafter(other[0].tilt->amplitude_rad_s, 0.0);  // one ulp
  EXPECT_EQ(flights.stage_ends_from_launch(other), nullptr) << "a different value";

  ASSERT_EQ(flights.fly(stages, 0, stages.size() - 2, FlightStart{}).termination, Termination::ok);
  EXPECT_EQ(flights.stage_ends_from_launch(stages), nullptr) << "a trial that stopped short of the last stage";

  const FlightOutcome to_stage_1 = flights.fly(stages, 0, 0, FlightStart{});
  ASSERT_EQ(flights.fly(stages, 1, stages.size() - 1, FlightStart::stored(to_stage_1)).termination, Termination::ok);
  EXPECT_EQ(flights.stage_ends_from_launch(stages), nullptr) << "a trial from a stored state";

  std::vector<StageSettings> falls = stages;
  falls[0].tilt->amplitude_rad_s = -0.2;  // pitches over into the ground
  ASSERT_NE(flights.fly(falls, 0, falls.size() - 1, FlightStart{}).termination, Termination::ok);
  EXPECT_EQ(flights.stage_ends_from_launch(falls), nullptr) << "a failed trial";
}

// The solver's use of it: a sweep case's final flight (no details, stage ends taken from the last
// trial) and `solve`'s (details, flown again with the budget carried along) agree exactly.
TEST(TrialFlights, ASolveWithoutDetailsEndsWhereOneWithDetailsEnds) {
  MissionSettings m = run1();
  m.stages[0].tilt->amplitude_rad_s = -0.001;
  m.targets.push_back(ascent::testing::psi_target(0, StageField::tilt_amplitude, -0.001, -0.005));

  SolveObservers bare;
  bare.final_flight_details = false;
  const Summary sweep_like = solve_mission(m, bare);
  const Summary solve_like = solve_mission(m);
  ASSERT_TRUE(sweep_like.ok()) << sweep_like.reason;
  ASSERT_TRUE(solve_like.ok()) << solve_like.reason;
  EXPECT_EQ(sweep_like.targets[0].values[0], solve_like.targets[0].values[0]);
  ASSERT_EQ(sweep_like.stages.size(), solve_like.stages.size());
  for (std::size_t i = 0; i < solve_like.stages.size(); ++i) expect_same(sweep_like.stages[i].end, solve_like.stages[i].end);
  expect_same(*sweep_like.final, *solve_like.final);
}

}  // namespace
