// A vehicle stage burnt in two stages of motion (Table 6's second stage: burn2 for a duration,
// a coast, burn2b without one, which burns all the propellant left), with a target varying the
// first burn's duration. The plan says burn2b burns what is left, and a sweep case or a mission
// loaded with --set burn2.duration=X follows it; a target's trials used to freeze burn2b at the
// duration derived for the first guess (issue 23, item 11), so the converged solve flew another
// flight than the same value loaded. Reference: that mission loaded with --set and no target; the
// converged flight must be it, bit for bit (==), and burn2b must have burnt the rest.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "../loader/loader_test_support.h"
#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

std::string split_burn_mission() {
  return testing::edited(testing::read_source_file("missions/vehicle/table6-problem-1.yaml"),
                         "  - id: burn2\n    vehicle_stage: second\n    intervals: 10\n",
                         "  - id: burn2\n    vehicle_stage: second\n    duration: 60 s\n    intervals: 10\n"
                         "  - id: coast1b\n    duration: 5 s\n    intervals: 5\n"
                         "  - id: burn2b\n    vehicle_stage: second\n    intervals: 10\n");
}

MissionSettings loaded(const std::vector<Override>& overrides = {}) {
  MissionSettings m = load_mission_text(split_burn_mission(), "m.yaml", overrides);
  m.expect.reset();
  return m;
}

TEST(Regression, SplitBurnTrialFollowsThePlan) {
  // The goal: coast1b's end altitude when burn2 lasts 52 s, so the target converges near there.
  MissionSettings at52 = loaded({{"burn2.duration", "52 s"}});
  at52.targets.clear();
  const Summary reference52 = solve_mission(at52);
  ASSERT_TRUE(reference52.ok()) << reference52.reason;
  const double goal_altitude_m = reference52.stages.at(3).end.altitude_m;

  MissionSettings m = loaded();
  m.targets.resize(1);
  TargetSettings& t = m.targets[0];
  t.vary.resize(1);
  t.vary[0].path = "burn2.duration";
  t.vary[0].parameter = {2, StageField::duration};
  t.vary[0].start = 50.0;
  t.second_guess = 55.0;
  t.vary[0].tolerance = 1e-9;
  t.at_stage_index = 3;  // coast1b
  t.goals = {{GoalKind::altitude, goal_altitude_m, 1e-4, {}}};
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  const double duration = s.targets.at(0).values.at(0);

  MissionSettings flown = loaded({{"burn2.duration", fmt::format("{} s", duration)}});
  flown.targets.clear();
  const Summary reference = solve_mission(flown);
  ASSERT_TRUE(reference.ok() && reference.final && s.final);
  // The solve flew exactly the flight the loader derives (burn2b's end time included).
  EXPECT_EQ(s.stages.at(4).end.time_s, reference.stages.at(4).end.time_s);
  EXPECT_EQ(s.final->speed_m_s, reference.final->speed_m_s);
  EXPECT_EQ(s.final->altitude_m, reference.final->altitude_m);
  EXPECT_EQ(s.final->mass_kg, reference.final->mass_kg);
}

}  // namespace
}  // namespace ascent
