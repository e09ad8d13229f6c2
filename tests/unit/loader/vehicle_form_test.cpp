// The vehicle form in the loader: binding the vehicle block and a stage of motion's
// vehicle_stage / drop, the checks only the vehicle form needs, --set on the contract's paths
// vehicle.payload and vehicle.STAGE_ID.FIELD, the raw form's keys, and the resolved mission's
// round trip.
//
// References: Table 6 of the RALLY 6 report (first stage 274000 lb with 264000 lb of propellant,
// I_sp 302.3 s, 665000 lbf; second 110000 lb with 105000 lb, 314.3 s, 220000 lbf; the program was
// fed 400000, 136000, 120000 and 10000 lb) and the report's SMD = T_vac / I_sp; interface.md for
// the paths. Masses are compared to 1e-12 relative (a few sums of doubles in another order than
// the test's), the round trip with == (shortest round-trip numbers), messages whole.
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "base/json_writer.h"
#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::edited;
using testing::error_of;
using testing::kind_of;
using testing::minimal_mission;
using testing::read_source_file;

constexpr double kLb = 0.45359237;
constexpr double kLbf = 4.4482216152605;

std::string table6() { return read_source_file("missions/vehicle/table6-problem-1.yaml"); }
std::string fixture() { return read_source_file("tests/fixtures/good/vehicle.yaml"); }

void expect_lb(double kg, double lb, const std::string& what) { EXPECT_NEAR(kg / kLb, lb, 1e-12 * lb) << what; }

TEST(VehicleForm, Table6DerivesTheProgramsMasses) {
  const MissionSettings m = load_mission_text(table6(), "t.yaml");
  ASSERT_TRUE(m.vehicle);
  ASSERT_EQ(m.stages.size(), 4u);
  expect_lb(m.stages[0].initial_mass_kg, 400000, "burn1");
  expect_lb(m.stages[1].initial_mass_kg, 136000, "coast1");
  expect_lb(m.stages[2].initial_mass_kg, 120000, "burn2");
  expect_lb(m.stages[3].initial_mass_kg, 10000, "coast2");
  EXPECT_NEAR(m.stages[0].mass_flow_kg_s, 665000 / 302.3 * kLb, 1e-12);
  EXPECT_NEAR(m.stages[0].duration_s, 264000 * 302.3 / 665000, 1e-12);
  EXPECT_NEAR(m.stages[2].duration_s, 105000 * 314.3 / 220000, 1e-12);
  EXPECT_EQ(m.stages[0].intervals, 40);
  ASSERT_TRUE(m.stages[0].tilt);
  EXPECT_EQ(m.stages[3].diameter_m, 10 * 0.3048);
  EXPECT_EQ(m.vehicle->motion[3].drops, std::optional<std::size_t>(1));
  EXPECT_EQ(m.vehicle->motion[2].burns, std::optional<std::size_t>(1));
}

// The report's IMA: a payload increment is added to every SMZ(I).
TEST(VehicleForm, SettingThePayloadMovesEveryStageMass) {
  const MissionSettings base = load_mission_text(table6(), "t.yaml");
  const MissionSettings heavier = load_mission_text(table6(), "t.yaml", {{"vehicle.payload", "12000 lb"}});
  for (std::size_t i = 0; i < base.stages.size(); ++i) {
    EXPECT_NEAR(heavier.stages[i].initial_mass_kg - base.stages[i].initial_mass_kg, 2000 * kLb, 1e-9) << base.stages[i].id;
    EXPECT_EQ(heavier.stages[i].duration_s, base.stages[i].duration_s);
  }
  // The file's ignition masses describe the vehicle as written: not held against a --set payload.
  EXPECT_EQ(heavier.vehicle->payload_kg, 12000 * kLb);
}

TEST(VehicleForm, SettingAVehicleStageFieldDerivesAgain) {
  const MissionSettings m = load_mission_text(table6(), "t.yaml", {{"vehicle.first.isp", "310 s"}});
  EXPECT_NEAR(m.stages[0].mass_flow_kg_s, 665000 * kLbf / (9.80665 * 310), 1e-12);
  EXPECT_NEAR(m.stages[0].duration_s, 264000 * kLb / m.stages[0].mass_flow_kg_s, 1e-12);
  const MissionSettings bigger = load_mission_text(table6(), "t.yaml", {{"vehicle.second.diameter", "4 m"}});
  EXPECT_EQ(bigger.stages[2].diameter_m, 4.0);
  EXPECT_EQ(bigger.stages[3].diameter_m, 4.0);   // the payload alone: the top stage's diameter
  EXPECT_EQ(bigger.stages[1].diameter_m, 3.048);  // the first stage still attached
}

TEST(VehicleForm, UnknownVehiclePathsAreSuggested) {
  EXPECT_EQ(error_of(table6(), {{"vehicle.frist.isp", "310 s"}}),
            "--set: found the path \"vehicle.frist.isp\", which this mission does not have, expected a path to a value "
            "of this mission: STAGE_ID.FIELD, STAGE_ID.tilt.FIELD, STAGE_ID.attitude.pitch.N, STAGE_ID.attitude.heading.N, "
            "environment.FIELD, integrator.FIELD, launch_site.FIELD, targets.N.FIELD "
            "(N from 1), vehicle.payload, vehicle.STAGE_ID.FIELD, capability.FIELD, name or description (did you mean "
            "vehicle.first.isp?)");
}

// A value the vehicle form derives may be written, as the resolved mission writes it, but must agree.
TEST(VehicleForm, WrittenDerivedValuesMustAgree) {
  const std::string burn1 = "    vehicle_stage: first\n";
  EXPECT_EQ(error_of(edited(table6(), burn1, burn1 + "    initial_mass: 400000 lb\n    thrust_ratio: 1.15\n")), "loaded");
  EXPECT_EQ(error_of(edited(table6(), burn1, burn1 + "    initial_mass: 400001 lb\n")),
            "m.yaml:45:19: burn1.initial_mass: found \"400001 lb\" (the vehicle gives 181437 kg), expected 181437 kg, "
            "derived from the vehicle, or no initial_mass: in the vehicle form the stages of motion follow from the "
            "vehicle");
  // Changing the vehicle from the command line moves the derived values; what the file wrote then
  // describes another vehicle and is not held against them.
  EXPECT_EQ(error_of(edited(table6(), burn1, burn1 + "    initial_mass: 400000 lb\n"), {{"vehicle.payload", "9000 lb"}}),
            "loaded");
  EXPECT_EQ(error_of(table6(), {{"burn1.initial_mass", "1000 kg"}}),
            "--set: burn1.initial_mass: found \"1000 kg\" (the vehicle gives 181437 kg), expected 181437 kg, derived from "
            "the vehicle, or no initial_mass: in the vehicle form the stages of motion follow from the vehicle");
}

// TargetVariedADerivedValue (fixed): a target could vary a value the vehicle sets
// (burn1.mass_flow), which the solver then changed in the stage alone, against the vehicle.
TEST(VehicleForm, TargetsVaryOnlyWhatTheVehicleLeavesToTheMission) {
  EXPECT_EQ(error_of(table6(), {{"targets.1.vary", "burn1.mass_flow"}, {"targets.1.guesses", "[900 kg/s, 950 kg/s]"}}),
            "--set: targets.1.vary: found \"burn1.mass_flow\", expected a value the vehicle form leaves to the "
            "mission (burn1.mass_flow is derived from the vehicle): a stage's duration or tilt");
  EXPECT_EQ(error_of(table6(), {{"targets.1.vary", "coast1.duration"}, {"targets.1.guesses", "[10 s, 12 s]"}}), "loaded");
}

TEST(VehicleForm, VehicleChecks) {
  const std::string m = fixture();
  EXPECT_EQ(error_of(edited(m, "propellant_mass: 264000 lb", "propellant_mass: 300000 lb")),
            "m.yaml:12:24: vehicle.first.propellant_mass: found \"300000 lb\" (more than the stage_mass, 124284 kg), "
            "expected a propellant mass of at most the stage mass, which includes it");
  EXPECT_EQ(error_of(edited(m, "payload: 10000 lb", "payload: -1 lb")),
            "m.yaml:7:12: vehicle.payload: found \"-1 lb\", expected a mass of 0 or more");
  EXPECT_EQ(error_of(edited(m, "isp: 302.3 s", "isp: 0 s")), "m.yaml:13:12: vehicle.first.isp: found \"0 s\", expected a time greater than 0");
  EXPECT_EQ(error_of(edited(m, "  - id: second", "  - id: first")),
            "m.yaml:18:11: vehicle.stages.2.id: found \"first\" again (vehicle stage 1 has it), expected a vehicle stage "
            "id no other vehicle stage has");
  EXPECT_EQ(error_of(edited(m, "  - id: first", "  - id: payload")).substr(0, 52),
            "m.yaml:9:11: vehicle.stages.1.id: found \"payload\" (a");
  EXPECT_EQ(error_of(edited(m, "    drop: first\n", "")), "loaded");  // the second burn drops it anyway
  EXPECT_EQ(error_of(edited(m, "    duration: 10 s\n    drop: first\n", "    drop: first\n")),
            "m.yaml:33:5: coast1.duration: found nothing (a coast without a duration), expected the coast's duration, "
            "or a vehicle_stage for this stage of motion to burn");
  EXPECT_EQ(error_of(edited(m, "    vehicle_stage: second\n", "")),
            "m.yaml:18:11: vehicle.second.id: found \"second\" (no stage of motion burns second), expected every vehicle "
            "stage burnt by a stage of motion with vehicle_stage: second (a stage that never burns is dead weight; leave "
            "it out of the vehicle)");
  EXPECT_EQ(kind_of(edited(m, "vehicle_stage: second", "vehicle_stage: third")), InputError::Kind::semantic);
  // Lift-off is checked with the vehicle's thrust, and the message points there.
  EXPECT_EQ(error_of(edited(m, "vacuum_thrust: 665000 lbf", "vacuum_thrust: 300000 lbf")),
            "m.yaml:14:22: vehicle.first.vacuum_thrust: found \"300000 lbf\" (a sea-level thrust of 1160406 N with "
            "thrust_ratio 1.15), expected a sea-level thrust above the lift-off weight 1777770 N (initial_mass * "
            "gravitational_parameter / earth_radius^2)");
}

// The contract's "Vehicle keys in the analyst's words": isp_sea_level or thrust_sea_level instead
// of thrust_ratio, at most one of the three. Table 6's x = 1.15 is a sea-level I_sp of
// 302.3 / 1.15 s (one mass flow at every pressure) or a sea-level thrust of 665000 / 1.15 lbf.
TEST(VehicleForm, SeaLevelIspOrThrustGivesTheThrustRatio) {
  const std::string m = fixture();
  const double written = load_mission_text(m, "m.yaml").stages[0].thrust_ratio;
  for (const std::string& key : {"isp_sea_level: 262.8695652173913 s", "thrust_sea_level: 578260.8695652174 lbf"}) {
    const MissionSettings a = load_mission_text(edited(m, "thrust_ratio: 1.15", key), "m.yaml");
    EXPECT_NEAR(a.stages[0].thrust_ratio, written, 1e-15 * written) << key;
    EXPECT_EQ(a.stages[1].thrust_ratio, a.stages[0].thrust_ratio) << key << ": the coast keeps the burn's";
    // The resolved mission writes the vehicle stage's key as given (no default thrust_ratio beside
    // it, which would be refused) and loads back to the same ratio, bit for bit.
    JsonWriter out;
    write_resolved_mission(out, a);
    const MissionSettings b = load_mission_text(out.str(), "b.json");
    EXPECT_FALSE(b.vehicle->stages[0].thrust_ratio) << key;
    EXPECT_EQ(b.vehicle->stages[0].isp_sea_level_s, a.vehicle->stages[0].isp_sea_level_s) << key;
    EXPECT_EQ(b.vehicle->stages[0].thrust_sea_level_n, a.vehicle->stages[0].thrust_sea_level_n) << key;
    EXPECT_EQ(b.stages[0].thrust_ratio, a.stages[0].thrust_ratio) << key;
  }
  EXPECT_EQ(load_mission_text(edited(m, "      thrust_ratio: 1.15\n", ""), "m.yaml").stages[0].thrust_ratio, 1.0)
      << "none of the three: no loss at sea level";
  EXPECT_EQ(error_of(edited(m, "thrust_ratio: 1.15", "thrust_sea_level: 578000 lbf\n      isp_sea_level: 262 s")),
            "m.yaml:16:7: vehicle.first.isp_sea_level: found both thrust_sea_level and isp_sea_level, expected "
            "isp_sea_level or thrust_sea_level, not both: each gives the sea-level performance, x of Eq. (5), and a "
            "stage has one");
  EXPECT_EQ(error_of(edited(m, "thrust_ratio: 1.15", "thrust_sea_level: 700000 lbf")),
            "m.yaml:15:25: vehicle.first.thrust_sea_level: found \"700000 lbf\" (above the vacuum_thrust, 2958067 N), "
            "expected a sea-level thrust of at most the vacuum thrust: the back pressure of the air can only lower it");
}

TEST(VehicleForm, TheRawFormKeepsItsRequiredKeys) {
  const std::string m = minimal_mission();
  EXPECT_EQ(error_of(edited(m, "    initial_mass: 400000 lb\n", "")),
            "m.yaml:6:5: burn1.initial_mass: found nothing (the key is missing), expected a mass: a number in kg or "
            "\"<number> <unit>\" with unit kg, g, t, lb (required without a vehicle block)");
  EXPECT_EQ(error_of(edited(m, "    duration: 10 s\n", "")).substr(0, 59),
            "m.yaml:18:5: coast1.duration: found nothing (the key is mis");
  EXPECT_EQ(kind_of(edited(m, "    diameter: 3 m\n    intervals: 40\n", "    intervals: 40\n")), InputError::Kind::semantic);
  EXPECT_EQ(error_of(edited(m, "    duration: 10 s\n", "    duration: 10 s\n    drop: first\n")),
            "m.yaml:20:11: coast1.drop: found \"first\" (the mission has no vehicle block), expected no drop without a "
            "vehicle block, which describes the stages it names");
}

TEST(VehicleForm, TheResolvedMissionLoadsBackToTheSameStages) {
  for (const std::string& text : {fixture(), table6()}) {
    const MissionSettings a = load_mission_text(text, "a.yaml");
    JsonWriter out;
    write_resolved_mission(out, a);
    const MissionSettings b = load_mission_text(out.str(), "b.json");  // JSON is YAML
    ASSERT_EQ(a.stages.size(), b.stages.size());
    for (std::size_t i = 0; i < a.stages.size(); ++i) {
      EXPECT_EQ(a.stages[i].duration_s, b.stages[i].duration_s) << a.stages[i].id;
      EXPECT_EQ(a.stages[i].initial_mass_kg, b.stages[i].initial_mass_kg) << a.stages[i].id;
      EXPECT_EQ(a.stages[i].mass_flow_kg_s, b.stages[i].mass_flow_kg_s) << a.stages[i].id;
      EXPECT_EQ(a.stages[i].vacuum_thrust_n, b.stages[i].vacuum_thrust_n) << a.stages[i].id;
      EXPECT_EQ(a.stages[i].thrust_ratio, b.stages[i].thrust_ratio) << a.stages[i].id;
      EXPECT_EQ(a.stages[i].diameter_m, b.stages[i].diameter_m) << a.stages[i].id;
      EXPECT_EQ(a.vehicle->motion[i].burns, b.vehicle->motion[i].burns) << a.stages[i].id;
      EXPECT_EQ(a.vehicle->motion[i].drops, b.vehicle->motion[i].drops) << a.stages[i].id;
    }
    ASSERT_EQ(a.vehicle->stages.size(), b.vehicle->stages.size());
    EXPECT_EQ(a.vehicle->payload_kg, b.vehicle->payload_kg);
    for (std::size_t k = 0; k < a.vehicle->stages.size(); ++k) {
      const VehicleStageSettings& s = a.vehicle->stages[k];
      const VehicleStageSettings& t = b.vehicle->stages[k];
      EXPECT_EQ(s.id, t.id);
      EXPECT_EQ(s.stage_mass_kg, t.stage_mass_kg);
      EXPECT_EQ(s.propellant_mass_kg, t.propellant_mass_kg);
      EXPECT_EQ(s.specific_impulse_s, t.specific_impulse_s);
      EXPECT_EQ(s.mass_flow_kg_s, t.mass_flow_kg_s);
      EXPECT_EQ(s.jettison_mass_kg, t.jettison_mass_kg);
      EXPECT_TRUE(t.ignition_mass_kg);  // written out, derived
    }
  }
}

TEST(VehicleForm, CapabilityBlock) {
  const std::string cap = read_source_file("missions/vehicle/table6-payload-capability.yaml");
  const MissionSettings m = load_mission_text(cap, "c.yaml");
  ASSERT_TRUE(m.capability);
  EXPECT_EQ(m.capability->lower_payload_kg, 5000 * kLb);
  EXPECT_EQ(m.capability->upper_payload_kg, 20000 * kLb);
  EXPECT_EQ(m.capability->condition, CapabilityCondition::perigee_altitude);
  EXPECT_EQ(m.capability->minimum, 185200.0);
  EXPECT_EQ(m.capability->tolerance_kg, 1.0);
  ASSERT_TRUE(m.expect && m.expect->capability);
  EXPECT_EQ(error_of(cap, {{"capability.bracket", "[10000 lb, 5000 lb]"}}),
            "--set: capability.bracket.2: found \"5000 lb\" (not above the first), expected a payload above the first: "
            "the bracket is [one that reaches the goal, one that does not]");
  EXPECT_EQ(error_of(cap, {{"capability.tolerance", "0 kg"}}),
            "--set: capability.tolerance: found \"0 kg\", expected a mass greater than 0");
  const std::string raw_with_capability =
      minimal_mission() + "capability: {maximize: vehicle.payload, bracket: [1 t, 2 t], min_inertial_speed: 7.8 km/s, "
                          "tolerance: 1 kg}\n";
  EXPECT_EQ(error_of(raw_with_capability),
            "m.yaml:29:13: capability: found a capability block without a vehicle block, expected a vehicle block: the "
            "capability search varies vehicle.payload");
  EXPECT_EQ(error_of(minimal_mission() + "expect:\n  capability: {value: 1 t, tolerance: 1 kg}\n"),
            "m.yaml:30:15: expect.capability: found an expected capability without a capability block, expected "
            "expect.capability only beside a capability block, which solves for it");
}

}  // namespace
}  // namespace ascent
