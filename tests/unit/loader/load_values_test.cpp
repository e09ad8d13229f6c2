// Good missions load into the settings they say, in SI, with every default the contract gives.
//
// References: tests/fixtures/good/contract-example.yaml is the contract's example mission
// (interface.md) with Table 6 of the report for its last two stages; the defaults are the
// contract's ("the defaults are the report's": K = 3.986012e14 m^3/s^2, R = 6378.145 km, p(0) =
// 101325 Pa; mass_flow and vacuum_thrust 0, thrust_ratio 1, rk4, at the last stage, 50
// iterations, goal_tolerance 1e-6 rad, 1 m or 1e-3 m/s). Expected values are written as the
// loader must compute them (the decimal times the defined factor, one rounding per operation),
// so == is the comparison.
#include <gtest/gtest.h>

#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::edited;
using testing::minimal_mission;

constexpr double kPound = 0.45359237;            // kg
constexpr double kPoundForce = 4.4482216152605;  // N

MissionSettings load_fixture(const std::string& name) {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/" + name);
}

TEST(LoadValues, TheContractExample) {
  const MissionSettings m = load_fixture("contract-example.yaml");
  EXPECT_EQ(m.name, "rally6-problem-1");
  EXPECT_EQ(m.description, "Problem 1 of the RALLY 6 report (Appendix D, run 1)");
  EXPECT_EQ(m.environment.gravitational_parameter_m3_s2, 3.986012e14);
  EXPECT_EQ(m.environment.earth_radius_m, 6378145.0);
  EXPECT_EQ(m.environment.sea_level_pressure_pa, 101325.0);
  EXPECT_EQ(m.environment.atmosphere, AtmosphereModel::rally6);
  EXPECT_EQ(m.environment.aerodynamics, AerodynamicsModel::rally6);
  EXPECT_EQ(m.integrator.method, IntegratorMethod::rk4);
  ASSERT_EQ(m.stages.size(), 4u);
  const StageSettings& burn1 = m.stages[0];
  EXPECT_EQ(burn1.id, "burn1");
  EXPECT_EQ(burn1.duration_s, 120.0);
  EXPECT_EQ(burn1.initial_mass_kg, 400000 * kPound);
  EXPECT_EQ(burn1.mass_flow_kg_s, 2200 * kPound);
  EXPECT_EQ(burn1.vacuum_thrust_n, 665000 * kPoundForce);
  EXPECT_EQ(burn1.thrust_ratio, 1.15);
  EXPECT_EQ(burn1.diameter_m, 3.0);
  EXPECT_EQ(burn1.intervals, 40);
  ASSERT_TRUE(burn1.tilt.has_value());
  EXPECT_EQ(burn1.tilt->amplitude_rad_s, -0.001);
  EXPECT_EQ(burn1.tilt->start_s, 10.0);
  EXPECT_EQ(burn1.tilt->duration_s, 25.0);
  const StageSettings& coast1 = m.stages[1];
  EXPECT_EQ(coast1.mass_flow_kg_s, 0.0);
  EXPECT_EQ(coast1.vacuum_thrust_n, 0.0);
  EXPECT_FALSE(coast1.tilt.has_value());
  EXPECT_EQ(m.stages[3].initial_mass_kg, 10000 * kPound);

  ASSERT_EQ(m.targets.size(), 1u);
  const TargetSettings& t = m.targets[0];
  EXPECT_EQ(t.vary[0].path, "burn1.tilt.amplitude");
  EXPECT_EQ(t.vary[0].parameter.stage_index, 0u);
  EXPECT_EQ(t.vary[0].parameter.field, StageField::tilt_amplitude);
  EXPECT_EQ(t.vary[0].start, -0.001);
  EXPECT_EQ(t.second_guess, -0.005);
  EXPECT_EQ(t.at_stage_index, 3u);
  EXPECT_EQ(t.goals[0].kind, GoalKind::flight_path_angle);
  EXPECT_EQ(t.goals[0].value, 0.0);
  EXPECT_EQ(t.vary[0].tolerance, 2e-6);
  EXPECT_EQ(t.max_iterations, 50);
  EXPECT_EQ(t.goals[0].tolerance, 1e-6);

  ASSERT_TRUE(m.expect.has_value());
  ASSERT_EQ(m.expect->targets.size(), 1u);
  EXPECT_EQ(m.expect->targets[0].values[0].value, -8.068e-3);
  EXPECT_EQ(m.expect->targets[0].values[0].tolerance, 1e-6);
  EXPECT_FALSE(m.expect->targets[0].values[0].rel_tolerance.has_value());
  ASSERT_TRUE(m.expect->final.has_value());
  EXPECT_EQ(m.expect->final->speed->value, 8424.0);
  EXPECT_EQ(m.expect->final->altitude->value, 89520.0);
  EXPECT_EQ(m.expect->final->range->value, 794000.0);
  EXPECT_EQ(m.expect->final->range->rel_tolerance, 1e-4);
  EXPECT_FALSE(m.expect->final->time.has_value());
  EXPECT_FALSE(m.expect->expect_failure);
}

TEST(LoadValues, DefaultsOfAMinimalMission) {
  const MissionSettings m = load_mission_text(minimal_mission(), "m.yaml");
  EXPECT_EQ(m.source, "m.yaml");
  EXPECT_EQ(m.description, "");
  EXPECT_EQ(m.environment.gravitational_parameter_m3_s2, 3.986012e14);
  EXPECT_EQ(m.environment.earth_radius_m, 6378145.0);
  EXPECT_EQ(m.environment.sea_level_pressure_pa, 101325.0);
  EXPECT_EQ(m.environment.atmosphere, AtmosphereModel::rally6);
  EXPECT_EQ(m.environment.aerodynamics, AerodynamicsModel::rally6);
  EXPECT_EQ(m.stages[1].mass_flow_kg_s, 0.0);
  EXPECT_EQ(m.stages[1].vacuum_thrust_n, 0.0);
  const TargetSettings& t = m.targets[0];
  EXPECT_EQ(t.at_stage_index, 1u);  // the last stage
  EXPECT_EQ(t.max_iterations, 50);
  EXPECT_EQ(t.goals[0].tolerance, 1e-6);  // rad, for a flight-path angle
  EXPECT_FALSE(m.expect.has_value());

  const std::string without_ratio = edited(minimal_mission(), "    thrust_ratio: 1.15\n    diameter: 3 m\n    intervals: 10\n",
                                           "    diameter: 3 m\n    intervals: 10\n");
  EXPECT_EQ(load_mission_text(without_ratio, "m.yaml").stages[1].thrust_ratio, 1.0);
}

TEST(LoadValues, GoalToleranceDefaultsByTheGoalsKind) {
  const auto goal_tolerance = [](const std::string& goal) {
    return load_mission_text(edited(minimal_mission(), "flight_path_angle: 0.3 rad", goal), "m.yaml").targets[0].goals[0].tolerance;
  };
  EXPECT_EQ(goal_tolerance("altitude: 100 km"), 1.0);
  EXPECT_EQ(goal_tolerance("range: 800 km"), 1.0);
  EXPECT_EQ(goal_tolerance("speed: 7.8 km/s"), 1e-3);
  const MissionSettings m = load_mission_text(edited(minimal_mission(), "flight_path_angle: 0.3 rad", "speed: 7.8 km/s"), "m.yaml");
  EXPECT_EQ(m.targets[0].goals[0].kind, GoalKind::speed);
  EXPECT_EQ(m.targets[0].goals[0].value, 7800.0);
}

TEST(LoadValues, EveryKeyInOtherUnits) {
  const MissionSettings m = load_fixture("full.yaml");
  EXPECT_EQ(m.description, "Every key given: quoted, with a colon: and a \xC3\xA9");
  EXPECT_EQ(m.environment.gravitational_parameter_m3_s2, 3.986012e14);
  EXPECT_EQ(m.environment.sea_level_pressure_pa, 101325.0);
  EXPECT_EQ(m.environment.atmosphere, AtmosphereModel::vacuum);
  EXPECT_EQ(m.environment.aerodynamics, AerodynamicsModel::none);
  EXPECT_EQ(m.stages[0].duration_s, 120.0);
  EXPECT_EQ(m.stages[0].vacuum_thrust_n, 665000.0 * kPoundForce);
  EXPECT_EQ(m.stages[0].diameter_m, 9.84 * 0.3048);
  EXPECT_EQ(m.stages[0].tilt->amplitude_rad_s, -0.0573 * (3.14159265358979323846 / 180.0));
  EXPECT_EQ(m.stages[1].initial_mass_kg, 61688.5);
  EXPECT_EQ(m.stages[2].diameter_m, 3.0);
  EXPECT_EQ(m.stages[2].tilt->start_s, 5.0);
  const TargetSettings& second = m.targets[1];
  EXPECT_EQ(second.vary[0].parameter.stage_index, 2u);
  EXPECT_EQ(second.vary[0].parameter.field, StageField::duration);
  EXPECT_EQ(second.second_guess, 156.0);
  EXPECT_EQ(second.goals[0].kind, GoalKind::altitude);
  EXPECT_EQ(second.goals[0].value, 100 * 1852.0);
  EXPECT_EQ(second.goals[0].tolerance, 3 * 0.3048);
  EXPECT_EQ(second.max_iterations, 1000);
  EXPECT_EQ(m.targets[0].goals[0].tolerance, 1e-5 * (3.14159265358979323846 / 180.0));
  ASSERT_EQ(m.expect->stages.size(), 2u);
  EXPECT_EQ(m.expect->stages[1].stage_index, 1u);
  EXPECT_EQ(m.expect->stages[1].state.altitude->value, 49190.0);
  EXPECT_EQ(m.expect->final->mass->value, 10000 * kPound);
  EXPECT_EQ(m.expect->targets[1].values[0].value, 150.0);
  EXPECT_TRUE(m.expect->expect_failure);
  EXPECT_EQ(m.expect->reason_substring, "out of range");
}

TEST(LoadValues, TheSchemaCommentIsJustAComment) {
  EXPECT_EQ(load_mission_text("# yaml-language-server: $schema=../../schemas/mission.schema.json\n" + minimal_mission(),
                              "m.yaml")
                .name,
            "fixture");
}

}  // namespace
}  // namespace ascent
