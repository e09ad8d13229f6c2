// TargetTrials (solve/trial.h): the one trial pipeline the secant and Newton targets fly through.
//
// Where the reference values come from: no hand numbers for states or residuals. A trial must be
// the trial the solver flew, so the references are the solver's own records (the secant's last
// iterate of missions/rally6/problem-1.yaml, Appendix D's Run 1) and flights built by hand with
// make_flight_plan and fly_stages from missions the loader derived (--set), compared with ==. The
// out-of-range sentence is the one a solve gives for Run 1's burn1 lengthened to 122 s: 2 s at
// 2200 lb/s leave coast1 1995.81 kg heavier than burn1 ends (tests/unit/flight/
// solve_mission_test.cpp), with the wording of solve/stage_parameter.cpp. The vehicle form is
// missions/vehicle/table6-problem-1.yaml (Table 6 of the report), whose coast1 begins with
// 136000 lb after a full burn1.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../../regression/report_vehicle.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "loader/load_mission.h"
#include "solve/solve_mission.h"
#include "solve/trial.h"
#include "solve/trial_flights.h"

namespace ascent {
namespace {

constexpr double kLb = 0.45359237;
const std::string kProblem1 = std::string(ASCENT_SOURCE_DIR) + "/missions/rally6/problem-1.yaml";
const std::string kTable6 = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-problem-1.yaml";

TEST(TargetTrials, ATrialOfTheConvergedTiltGivesTheSecantsLastResidual) {
  const MissionSettings m = load_mission_file(kProblem1);
  const Summary solved = solve_mission(m);
  ASSERT_TRUE(solved.ok()) << solved.reason;
  const TargetIterate& last = solved.targets.at(0).iterations.back();

  TrialFlights flights(m, m.stages);
  TargetTrials trials(m, 0, m.stages, StoredState{}, flights);
  const TrialResult& trial = trials.fly(last.values);
  ASSERT_TRUE(trial.flew()) << trial.failure_reason;
  EXPECT_EQ(trial.residuals.at(0), last.residuals.at(0));
  EXPECT_EQ(trials.count(), 1u);
  EXPECT_FALSE(trials.iterate(1, last.values, trial.residuals).failure);
  EXPECT_EQ(trials.stages()[0].tilt->amplitude_rad_s, last.values[0]);
}

TEST(TargetTrials, AValueOutOfRangeFailsWithTheSolvesSentence) {
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.0080677, 10.0, 25.0}, std::nullopt);
  m.targets = {ascent::testing::psi_target(0, StageField::duration, 122.0, 118.0)};
  m.targets[0].vary[0].path = "burn1.duration";
  const std::string why = "coast1 begins with 61688.6 kg, 1995.81 kg more than burn1 ends with";

  TrialFlights flights(m, m.stages);
  TargetTrials trials(m, 0, m.stages, StoredState{}, flights);
  const TrialResult& trial = trials.fly({122.0});
  EXPECT_EQ(trial.failure, Termination::parameter_out_of_range);
  EXPECT_EQ(trial.failure_reason, "trial value 122 is out of range: " + why);
  EXPECT_FALSE(trial.failed_flight);
  EXPECT_TRUE(std::isnan(trial.residuals.at(0)));
  const TargetIterate iterate = trials.iterate(1, {122.0}, trial.residuals);
  EXPECT_EQ(iterate.failure, Termination::parameter_out_of_range);
  EXPECT_EQ(iterate.failure_reason, trial.failure_reason);
  // The first guess failing ends the solve with that very sentence.
  EXPECT_EQ(solve_mission(m).reason, trial.failure_reason);

  // A target that varies a list names its values by path and unit.
  m.targets[0].method = TargetMethod::newton;
  TargetTrials listed(m, 0, m.stages, StoredState{}, flights);
  EXPECT_EQ(listed.fly({122.0}).failure_reason, "trial values (burn1.duration = 122 s) are out of range: " + why);
  // And the next trial in range flies again, the failure gone.
  EXPECT_TRUE(listed.fly({119.0}).flew());
  EXPECT_EQ(listed.last().failure_reason, "");
}

TEST(TargetTrials, AFlightThatStopsEarlyIsTheTrialsFailure) {
  MissionSettings m = load_mission_file(kProblem1);
  std::vector<StageSettings> stages = m.stages;
  stages[0].tilt->amplitude_rad_s = -0.05;  // turns it over so far that it hits the ground in burn1
  const FlightOutcome by_hand = fly_stages(make_flight_plan(m, stages), 0, 3, launch_state(), NoFlightObserver{});
  ASSERT_NE(by_hand.termination, Termination::ok);

  TrialFlights flights(m, m.stages);
  TargetTrials trials(m, 0, m.stages, StoredState{}, flights);
  const TrialResult& trial = trials.fly({-0.05});
  EXPECT_EQ(trial.failure, by_hand.termination);
  ASSERT_TRUE(trial.failed_flight);
  EXPECT_EQ(trial.failed_flight->stage_index, by_hand.stage_index);
  EXPECT_EQ(trial.failed_flight->time_s, by_hand.time_s);
  EXPECT_EQ(trial.failure_reason.rfind("flight failed in stage " + m.stages[by_hand.stage_index].id + " at t = ", 0), 0u)
      << trial.failure_reason;
}

// A target varying burn1's duration in the vehicle form: each trial derives the later stages
// again, so coast1 carries the propellant a shorter burn leaves, and a trial after another is
// the same as the first (nothing stays from the trial before).
TEST(TargetTrials, AVehicleDurationTrialDerivesTheLaterStagesMasses) {
  MissionSettings m = load_mission_file(kTable6);
  m.expect.reset();
  TargetSettings& t = m.targets.at(0);
  t.vary.at(0).path = "burn1.duration";
  t.vary[0].parameter = {0, StageField::duration};
  t.at_stage_index = 1;  // the end of coast1
  t.goals = {{GoalKind::altitude, 40e3, 1e-3, {}}};

  const MissionSettings loaded = load_mission_file(kTable6, {{"burn1.duration", "100 s"}});
  EXPECT_GT(loaded.stages[1].initial_mass_kg, 136000.0 * kLb + 1000.0);  // heavier than after a full burn
  const FlightOutcome by_hand =
      fly_stages(make_flight_plan(loaded, loaded.stages), 0, 1, launch_state(), NoFlightObserver{});
  ASSERT_EQ(by_hand.termination, Termination::ok);

  TrialFlights flights(m, m.stages);
  TargetTrials trials(m, 0, m.stages, StoredState{}, flights);
  for (double duration : {100.0, 110.0, 100.0}) {
    const TrialResult& trial = trials.fly({duration});
    ASSERT_TRUE(trial.flew()) << trial.failure_reason;
    if (duration != 100.0) continue;
    for (std::size_t i = 0; i < loaded.stages.size(); ++i) {
      EXPECT_EQ(trials.stages()[i].initial_mass_kg, loaded.stages[i].initial_mass_kg) << loaded.stages[i].id;
      EXPECT_EQ(trials.stages()[i].duration_s, loaded.stages[i].duration_s) << loaded.stages[i].id;
    }
    EXPECT_EQ(trial.residuals.at(0), by_hand.state.altitude_m - 40e3);
  }

  // The converged value goes into the solve's stages as the trials wrote it.
  std::vector<StageSettings> stages = m.stages;
  trials.set_converged({100.0}, stages);
  EXPECT_EQ(stages[1].initial_mass_kg, loaded.stages[1].initial_mass_kg);
  EXPECT_EQ(stages[3].initial_mass_kg, loaded.stages[3].initial_mass_kg);
}

}  // namespace
}  // namespace ascent
