// A target that varies a burn's duration in the vehicle form: each trial derives the stages of
// motion again, so the propellant a shorter burn leaves stays in the vehicle and the next stage of
// motion starts heavier (the first stage rides through coast1, Table 6's 136000 lb after a full
// burn). Reference: the same mission loaded with --set burn1.duration=<the converged value> and no
// target, which the loader derives from the vehicle; the converged flight must be that flight,
// bit for bit (==). VehicleDurationTargetFlewStaleMasses (fixed): trials used to change the
// duration alone, flying coast1 with a full burn's mass.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "loader/load_mission.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

const std::string kTable6 = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-problem-1.yaml";

TEST(VehicleDurationTarget, TrialsDeriveTheLaterStagesAgain) {
  MissionSettings m = load_mission_file(kTable6);
  m.expect.reset();
  TargetSettings& t = m.targets.at(0);
  t.vary.at(0).path = "burn1.duration";
  t.vary[0].parameter = {0, StageField::duration};
  t.vary[0].start = 100.0;
  t.second_guess = 110.0;
  t.vary[0].tolerance = 1e-9;
  t.at_stage_index = 1;  // the end of coast1
  t.goals = {{GoalKind::altitude, 40e3, 1e-3, {}}};
  const Summary s = solve_mission(m);
  ASSERT_TRUE(s.ok()) << s.reason;
  const double duration = s.targets.at(0).values.at(0);
  ASSERT_LT(duration, 115.0);  // a partial burn: propellant is left

  MissionSettings flown = load_mission_file(kTable6, {{"burn1.duration", fmt::format("{} s", duration)}});
  EXPECT_GT(flown.stages[1].initial_mass_kg, 61688.56 + 1000.0);  // heavier than after a full burn
  flown.targets.clear();
  flown.expect.reset();
  const Summary reference = solve_mission(flown);
  ASSERT_TRUE(reference.ok() && reference.final && s.final);
  EXPECT_EQ(s.final->speed_m_s, reference.final->speed_m_s);
  EXPECT_EQ(s.final->altitude_m, reference.final->altitude_m);
  EXPECT_EQ(s.final->range_m, reference.final->range_m);
  EXPECT_EQ(s.final->mass_kg, reference.final->mass_kg);
}

}  // namespace
}  // namespace ascent
