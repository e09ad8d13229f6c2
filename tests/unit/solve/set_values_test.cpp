// set_values (solve/set_values.h): the one way a trial, a sweep case and the payload capability
// change the values the vehicle form derives its stages of motion from.
//
// Where the reference values come from: no hand numbers for the masses. The reference is the
// loader, which derives the stages from the vehicle when it binds a mission written with --set
// (missions/vehicle/table6-problem-1.yaml, Table 6 of the report): the stages set_values() leaves
// must be those, compared with == on every double. The messages are those the range checks and the
// derivation word (solve/stage_parameter.cpp, vehicle/derive_stages.cpp): "burning 124727 kg of
// first's 119748 kg" is 125 s at Table 6's first-stage flow (665000 lbf / 302.3 s = 2199.80 lb/s)
// against its 264000 lb of propellant; "1995.81 kg more" is Run 1's burn1 lengthened by 2 s at
// 2200 lb/s (tests/unit/flight/solve_mission_test.cpp has the same case through a whole solve).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "../../regression/report_vehicle.h"
#include "loader/load_mission.h"
#include "solve/set_values.h"

namespace ascent {
namespace {

constexpr double kLb = 0.45359237;
const std::string kTable6 = std::string(ASCENT_SOURCE_DIR) + "/missions/vehicle/table6-problem-1.yaml";

MissionValue burn1_duration(double s) { return MissionValue::stage({0, StageField::duration}, s); }

void expect_same_stages(const std::vector<StageSettings>& got, const std::vector<StageSettings>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].duration_s, want[i].duration_s) << got[i].id;
    EXPECT_EQ(got[i].initial_mass_kg, want[i].initial_mass_kg) << got[i].id;
    EXPECT_EQ(got[i].mass_flow_kg_s, want[i].mass_flow_kg_s) << got[i].id;
    EXPECT_EQ(got[i].vacuum_thrust_n, want[i].vacuum_thrust_n) << got[i].id;
  }
}

TEST(SetValues, APayloadDerivesEveryStageMassAgainAsTheLoaderDoes) {
  MissionSettings m = load_mission_file(kTable6);
  const double payload_kg = 12000.0 * kLb;
  EXPECT_EQ(set_values(m, {MissionValue::payload(payload_kg)}, RangeChecks::none), "");
  EXPECT_EQ(m.vehicle->payload_kg, payload_kg);
  const MissionSettings loaded = load_mission_file(kTable6, {{"vehicle.payload", "12000 lb"}});
  expect_same_stages(m.stages, loaded.stages);
  EXPECT_GT(m.stages[3].initial_mass_kg, 10000.0 * kLb);  // the final coast carries the heavier payload
  expect_same_stages(with_payload(load_mission_file(kTable6), payload_kg).stages, loaded.stages);
}

TEST(SetValues, ABurnsDurationGoesIntoTheVehiclesPlanAndTheLaterStagesMove) {
  MissionSettings m = load_mission_file(kTable6);
  EXPECT_EQ(set_values(m, {burn1_duration(100.0)}, RangeChecks::trial), "");
  EXPECT_EQ(m.vehicle->motion[0].duration_s, 100.0);
  const MissionSettings loaded = load_mission_file(kTable6, {{"burn1.duration", "100 s"}});
  expect_same_stages(m.stages, loaded.stages);
  EXPECT_GT(m.stages[1].initial_mass_kg, 136000.0 * kLb + 1000.0);  // heavier than after a full burn
}

TEST(SetValues, AStageValueTheVehicleDoesNotReadDerivesNothing) {
  MissionSettings m = load_mission_file(kTable6);
  const std::vector<StageSettings> before = m.stages;
  EXPECT_EQ(set_values(m, {MissionValue::stage({0, StageField::tilt_amplitude}, -0.008)}, RangeChecks::trial), "");
  EXPECT_EQ(m.stages[0].tilt->amplitude_rad_s, -0.008);
  expect_same_stages(m.stages, before);
}

TEST(SetValues, AnUnderivableDurationSaysWhyAndLeavesTheOtherStagesAsTheyWere) {
  MissionSettings m = load_mission_file(kTable6);
  const double coast1_kg = m.stages[1].initial_mass_kg;
  const std::string problem = set_values(m, {burn1_duration(125.0)}, RangeChecks::none);
  EXPECT_EQ(problem.rfind("burn1.duration: burning 124727 kg of first's 119748 kg", 0), 0u) << problem;
  EXPECT_EQ(m.stages[0].duration_s, 125.0);  // the value written stays
  EXPECT_EQ(m.stages[1].initial_mass_kg, coast1_kg);
}

// A burn longer than the whole vehicle's mass lasts breaks its stage's range and the propellant
// both: a trial names the stage's range (the value as the solver set it), a sweep case, which
// checks every setting afterwards, the derivation's.
TEST(SetValues, ATrialChecksTheStagesAsWrittenBeforeTheDerivation) {
  MissionSettings trial = load_mission_file(kTable6);
  const std::string as_trial = set_values(trial, {burn1_duration(1000.0)}, RangeChecks::trial);
  EXPECT_EQ(as_trial.rfind("mass at the end of the stage would be -", 0), 0u) << as_trial;
  MissionSettings sweep_case = load_mission_file(kTable6);
  const std::string as_case = set_values(sweep_case, {burn1_duration(1000.0)}, RangeChecks::none);
  EXPECT_EQ(as_case.rfind("burn1.duration: burning ", 0), 0u) << as_case;
}

TEST(SetValues, TheStagesFormDerivesNothingAndATrialChecksTheStaging) {
  MissionSettings m = ascent::testing::report_mission(TiltSettings{-0.0080677, 10.0, 25.0}, std::nullopt);
  const double coast1_kg = m.stages[1].initial_mass_kg;
  EXPECT_EQ(set_values(m, {burn1_duration(122.0)}, RangeChecks::none), "");
  EXPECT_EQ(m.stages[1].initial_mass_kg, coast1_kg);
  EXPECT_EQ(set_values(m, {burn1_duration(122.0)}, RangeChecks::trial),
            "coast1 begins with 61688.6 kg, 1995.81 kg more than burn1 ends with");
  EXPECT_THROW(set_values(m, {MissionValue::payload(1.0)}, RangeChecks::none), std::logic_error);
}

}  // namespace
}  // namespace ascent
