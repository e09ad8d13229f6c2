// The vehicle form's derivation, checked by hand against Table 6 of the RALLY 6 report.
//
// Reference values: Table 6 (first stage: ignition 400000 lb, stage 274000 lb, propellant
// 264000 lb, vacuum I_sp 302.3 s, vacuum thrust 665000 lbf, thrust ratio 1.15, 10 ft; second
// stage: 120000, 110000, 105000 lb, 314.3 s, 220000 lbf, ratio 1, 10 ft) and the report's
// relations SMZ = M0, SMD = T_vac / I_sp (lbf and lb/s), TBD * SMD = M_p. Worked by hand:
// SMD = 665000 / 302.3 = 2199.80152... lb/s and 220000 / 314.3 = 699.96818... lb/s; TBD =
// 264000 * 302.3 / 665000 = 120.01082706... s and 105000 * 314.3 / 220000 = 150.00681818... s;
// the masses of the stages of motion are the ones the program was fed (400000, 136000, 120000,
// 10000 lb) once the 6000 lb Table 6 leaves unexplained is the first stage's jettison mass.
// Tolerances: 1e-14 relative, a few roundings of the double arithmetic (the derivation is exact
// algebra on the inputs); masses summed in another order than by hand differ by ~1e-16.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "vehicle/derive_stages.h"

namespace ascent {
namespace {

constexpr double kLb = 0.45359237;         // kg
constexpr double kLbf = 4.4482216152605;   // N
constexpr double kRel = 1e-14;

VehicleStageSettings table6_stage(const char* id, double stage_lb, double propellant_lb, double isp_s, double thrust_lbf,
                                  double ratio, double jettison_lb) {
  VehicleStageSettings s;
  s.id = id;
  s.stage_mass_kg = stage_lb * kLb;
  s.propellant_mass_kg = propellant_lb * kLb;
  s.specific_impulse_s = isp_s;
  s.vacuum_thrust_n = thrust_lbf * kLbf;
  s.thrust_ratio = ratio;
  s.diameter_m = 10 * 0.3048;
  s.jettison_mass_kg = jettison_lb * kLb;
  return s;
}

MotionStagePlan burn(std::size_t k) {
  MotionStagePlan p;
  p.burns = k;
  return p;
}

MotionStagePlan coast(double duration_s, std::optional<std::size_t> drops = std::nullopt) {
  MotionStagePlan p;
  p.duration_s = duration_s;
  p.drops = drops;
  return p;
}

// Problem 1's stages of motion: burn, coast, burn, coast; the spent second stage dropped at the
// start of the last coast, as the report's 10000 lb there says.
VehicleSettings table6() {
  VehicleSettings v;
  v.payload_kg = 10000 * kLb;
  v.stages = {table6_stage("first", 274000, 264000, 302.3, 665000, 1.15, 6000),
              table6_stage("second", 110000, 105000, 314.3, 220000, 1.0, 0)};
  v.motion = {burn(0), coast(10), burn(1), coast(10, 1)};
  return v;
}

std::vector<StageSettings> motion_ids(std::size_t n) {
  const char* ids[] = {"burn1", "coast1", "burn2", "coast2", "burn3", "coast3"};
  std::vector<StageSettings> stages(n);
  for (std::size_t i = 0; i < n; ++i) {
    stages[i].id = ids[i];
    stages[i].intervals = 10;
  }
  return stages;
}

void expect_rel(double got, double want, const char* what) { EXPECT_NEAR(got, want, kRel * std::fabs(want)) << what; }

TEST(DeriveStages, Table6ByHand) {
  const DerivedVehicle d = derive_vehicle(table6(), motion_ids(4));
  ASSERT_FALSE(d.problem);
  const auto& s = d.stages;
  expect_rel(s[0].mass_flow_kg_s, 665000.0 / 302.3 * kLb, "SMD 1 = T_vac / I_sp");
  expect_rel(s[0].mass_flow_kg_s / kLb, 2199.8015216672180, "SMD 1 in lb/s");
  expect_rel(s[2].mass_flow_kg_s / kLb, 699.96818326439707, "SMD 3 in lb/s");
  expect_rel(s[0].duration_s, 120.01082706766917, "TBD 1 = M_p / SMD");
  expect_rel(s[2].duration_s, 150.00681818181818, "TBD 3");
  EXPECT_EQ(s[1].duration_s, 10.0);
  EXPECT_EQ(s[3].duration_s, 10.0);
  expect_rel(s[0].initial_mass_kg / kLb, 400000, "SMZ 1");
  expect_rel(s[1].initial_mass_kg / kLb, 136000, "SMZ 2: the spent first stage rides through the coast");
  expect_rel(s[2].initial_mass_kg / kLb, 120000, "SMZ 3: first stage and 6000 lb jettison dropped at ignition");
  expect_rel(s[3].initial_mass_kg / kLb, 10000, "SMZ 4: the payload alone");
  expect_rel(s[0].vacuum_thrust_n, 665000 * kLbf, "TH 1");
  expect_rel(s[2].vacuum_thrust_n, 220000 * kLbf, "TH 3");
  EXPECT_EQ(s[1].vacuum_thrust_n, 0.0);
  EXPECT_EQ(s[1].mass_flow_kg_s, 0.0);
  EXPECT_EQ(s[0].thrust_ratio, 1.15);
  EXPECT_EQ(s[1].thrust_ratio, 1.15);  // a coast keeps the ratio of the stage last burnt, as the report typed it
  EXPECT_EQ(s[2].thrust_ratio, 1.0);
  EXPECT_EQ(s[3].thrust_ratio, 1.0);
  for (const auto& stage : s) EXPECT_DOUBLE_EQ(stage.diameter_m, 3.048) << stage.id;
  // Every propellant burnt: the end of each burn is the next coast's start before any drop.
  expect_rel(s[0].initial_mass_kg - s[0].mass_flow_kg_s * s[0].duration_s, s[1].initial_mass_kg, "burnout 1");
  EXPECT_EQ(d.dropped[2], std::vector<std::size_t>{0});
  EXPECT_EQ(d.dropped[3], std::vector<std::size_t>{1});
  EXPECT_TRUE(d.dropped[0].empty() && d.dropped[1].empty());
}

TEST(DeriveStages, KeepsIdsIntervalsAndTilts) {
  std::vector<StageSettings> motion = motion_ids(4);
  motion[0].intervals = 40;
  motion[0].tilt = TiltSettings{-0.001, 10, 25};
  const DerivedVehicle d = derive_vehicle(table6(), motion);
  EXPECT_EQ(d.stages[0].id, "burn1");
  EXPECT_EQ(d.stages[0].intervals, 40);
  ASSERT_TRUE(d.stages[0].tilt);
  EXPECT_EQ(d.stages[0].tilt->amplitude_rad_s, -0.001);
}

TEST(DeriveStages, IgnitionMassesAreTable6s) {
  const VehicleSettings v = table6();
  expect_rel(vehicle_ignition_mass_kg(v, 0) / kLb, 400000, "M0 first");
  expect_rel(vehicle_ignition_mass_kg(v, 1) / kLb, 120000, "M0 second");
  // The derivation sums the first ignition the same way: bit for bit.
  EXPECT_EQ(vehicle_ignition_mass_kg(v, 0), derive_vehicle(v, motion_ids(4)).stages[0].initial_mass_kg);
}

// The report's IMA adds a payload increment to every SMZ(I); so does a payload change here.
TEST(DeriveStages, APayloadChangeMovesEveryStageMass) {
  VehicleSettings heavier = table6();
  heavier.payload_kg += 2000 * kLb;
  const DerivedVehicle a = derive_vehicle(table6(), motion_ids(4));
  const DerivedVehicle b = derive_vehicle(heavier, motion_ids(4));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(b.stages[i].initial_mass_kg - a.stages[i].initial_mass_kg, 2000 * kLb, 1e-9) << a.stages[i].id;
    EXPECT_EQ(b.stages[i].duration_s, a.stages[i].duration_s);
    EXPECT_EQ(b.stages[i].mass_flow_kg_s, a.stages[i].mass_flow_kg_s);
  }
}

TEST(DeriveStages, AGivenMassFlowIsUsedAsIs) {
  VehicleSettings v = table6();
  v.stages[0].specific_impulse_s.reset();
  v.stages[0].mass_flow_kg_s = 2200 * kLb;  // the report's rounded SMD
  const DerivedVehicle d = derive_vehicle(v, motion_ids(4));
  EXPECT_EQ(d.stages[0].mass_flow_kg_s, 2200 * kLb);
  expect_rel(d.stages[0].duration_s, 120.0, "TBD = 264000 / 2200");
}

// The contract's "Vehicle keys in the analyst's words": x of Eq. (5) from a sea-level I_sp or a
// sea-level thrust. Eq. (6) at p = p_sl gives T_sl = T_vac / x; one mass flow at every pressure
// makes I_sp,sl = T_sl / (g0 mdot) = I_sp / x. So Table 6's x = 1.15 is a sea-level I_sp of
// 302.3 / 1.15 = 262.8695652... s, or a sea-level thrust of 665000 / 1.15 = 578260.869... lbf.
TEST(DeriveStages, SeaLevelPerformanceInTheAnalystsWords) {
  VehicleSettings v = table6();
  v.stages[0].thrust_ratio.reset();
  EXPECT_EQ(derive_vehicle(v, motion_ids(4)).stages[0].thrust_ratio, 1.0) << "none of the three: x = 1";

  v.stages[0].isp_sea_level_s = 302.3 / 1.15;
  expect_rel(derive_vehicle(v, motion_ids(4)).stages[0].thrust_ratio, 1.15, "x = isp / isp_sea_level");
  expect_rel(derive_vehicle(v, motion_ids(4)).stages[1].thrust_ratio, 1.15, "the coast keeps the burn's x");

  v.stages[0].isp_sea_level_s.reset();
  v.stages[0].thrust_sea_level_n = 665000 / 1.15 * kLbf;
  expect_rel(derive_vehicle(v, motion_ids(4)).stages[0].thrust_ratio, 1.15, "x = vacuum_thrust / thrust_sea_level");

  // A stage given by its mass flow: its vacuum I_sp is T_vac / (g0 mdot) = 314.3 s for Table 6's
  // second stage written as 220000 / 314.3 lb/s.
  v.stages[1].specific_impulse_s.reset();
  v.stages[1].mass_flow_kg_s = 220000 / 314.3 * kLb;
  v.stages[1].thrust_ratio.reset();
  v.stages[1].isp_sea_level_s = 314.3 / 1.25;
  expect_rel(derive_vehicle(v, motion_ids(4)).stages[2].thrust_ratio, 1.25, "x from the mass-flow form's I_sp");
}

TEST(DeriveStages, ADropOnACoastSheds) {
  VehicleSettings v = table6();
  v.motion[1].drops = 0;  // drop the spent first stage before the coast instead
  const DerivedVehicle d = derive_vehicle(v, motion_ids(4));
  ASSERT_FALSE(d.problem);
  expect_rel(d.stages[1].initial_mass_kg / kLb, 120000, "coast without the first stage and its interstage");
  expect_rel(d.stages[2].initial_mass_kg / kLb, 120000, "nothing more to drop at the second ignition");
  EXPECT_EQ(d.dropped[1], std::vector<std::size_t>{0});
  EXPECT_TRUE(d.dropped[2].empty());
  // Diameter of the lowest stage attached; the thrust ratio of the stage last burnt.
  EXPECT_DOUBLE_EQ(d.stages[1].diameter_m, 3.048);
  EXPECT_EQ(d.stages[1].thrust_ratio, 1.15);
}

// A restartable second stage: part of its propellant, a coast, the rest.
TEST(DeriveStages, APartialBurnLeavesPropellantForTheNext) {
  VehicleSettings v = table6();
  MotionStagePlan first_part = burn(1);
  first_part.duration_s = 50.0;
  v.motion = {burn(0), coast(10), first_part, coast(100), burn(1), coast(10, 1)};
  const DerivedVehicle d = derive_vehicle(v, motion_ids(6));
  ASSERT_FALSE(d.problem);
  const double flow = 220000.0 / 314.3 * kLb;
  EXPECT_EQ(d.stages[2].duration_s, 50.0);
  expect_rel(d.stages[4].duration_s, (105000 * kLb - 50.0 * flow) / flow, "the rest of the propellant");
  expect_rel(d.stages[3].initial_mass_kg, 120000 * kLb - 50.0 * flow, "the coast between the two burns");
  expect_rel(d.stages[4].initial_mass_kg, d.stages[3].initial_mass_kg, "no drop at a restart");
  expect_rel(d.stages[5].initial_mass_kg / kLb, 10000, "the payload alone");
}

TEST(DeriveStages, ProblemsNameTheStageOfMotionAndKey) {
  const auto problem_of = [](VehicleSettings v, std::size_t n) {
    const DerivedVehicle d = derive_vehicle(v, motion_ids(n));
    return d.problem ? d.problem->key + ": " + d.problem->found + "; " + d.problem->expected : std::string("none");
  };
  VehicleSettings back = table6();
  back.motion = {burn(0), coast(10), burn(1), burn(0)};
  EXPECT_EQ(problem_of(back, 4),
            "vehicle_stage: first was dropped at the start of burn2; a vehicle stage still attached at the start of "
            "coast2: stages burn bottom to top");
  VehicleSettings no_duration = table6();
  no_duration.motion[1].duration_s.reset();
  EXPECT_EQ(problem_of(no_duration, 4),
            "duration: a coast without a duration; the coast's duration, or a vehicle_stage for this stage of motion "
            "to burn");
  VehicleSettings too_long = table6();
  too_long.motion[0].duration_s = 121.0;
  EXPECT_EQ(problem_of(too_long, 4),
            "duration: burning 120735 kg of first's 119748 kg of propellant left; a burn of at most 120.011 s (the "
            "propellant left over the mass flow 997.813 kg/s), or no duration to burn it all");
  VehicleSettings twice = table6();
  twice.motion = {burn(0), burn(0), burn(1), coast(10, 1)};
  EXPECT_EQ(problem_of(twice, 4), "vehicle_stage: first has no propellant left after burn1; a vehicle stage with propellant left");
  VehicleSettings unburnt = table6();
  unburnt.motion = {burn(0), coast(10), coast(10), coast(10)};
  const DerivedVehicle d = derive_vehicle(unburnt, motion_ids(4));
  ASSERT_TRUE(d.problem);
  EXPECT_EQ(d.problem->vehicle_index, std::optional<std::size_t>(1));
  EXPECT_EQ(d.problem->key, "id");
  VehicleSettings dropped_twice = table6();
  dropped_twice.motion[3].drops = 0;
  EXPECT_EQ(problem_of(dropped_twice, 4),
            "drop: first was dropped at the start of burn2; a vehicle stage still attached at the start of coast2");
}

TEST(DeriveStages, StagesAreDerivedAgainAfterAChange) {
  std::vector<StageSettings> stages = motion_ids(4);
  VehicleSettings vehicle = table6();
  derive_stages(vehicle, stages);
  const double before = stages[3].initial_mass_kg;
  vehicle.payload_kg = 12000 * kLb;
  derive_stages(vehicle, stages);
  expect_rel(stages[3].initial_mass_kg, before + 2000 * kLb, "the payload-only coast");
  vehicle.motion[1].duration_s.reset();
  EXPECT_THROW(derive_stages(vehicle, stages), std::invalid_argument);
}

}  // namespace
}  // namespace ascent
