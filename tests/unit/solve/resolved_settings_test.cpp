// The mission as flown (solve/resolved_settings.h): converged values, a capability's payload and
// the vehicle form's derived stages written where the final flight used them.
//
// References: the solve itself (solve_mission's final flight is the flight the resolved settings
// must give, compared ==, as they are the same computation on the same doubles); the loader with
// --set (loading the mission with the converged duration or the payload set gives the stages the
// vehicle derives for it, the reference vehicle_duration_target_test.cpp uses too); the interface
// spec's "The resolved mission" for the name, description, expect and table paths. Summaries
// made by hand stand in for solves where only their values matter, so each case is exact and
// fast. No tolerances: every comparison is == on the same doubles.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "loader/load_mission.h"
#include "loader/mission_yaml.h"
#include "solve/resolved_settings.h"
#include "solve/set_values.h"
#include "solve/solve_mission.h"

namespace ascent {
namespace {

const std::string kSource = ASCENT_SOURCE_DIR;
const std::filesystem::path kFolder = "/runs/out/p1";

void expect_same_stages(const std::vector<StageSettings>& a, const std::vector<StageSettings>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].duration_s, b[i].duration_s) << a[i].id;
    EXPECT_EQ(a[i].initial_mass_kg, b[i].initial_mass_kg) << a[i].id;
    EXPECT_EQ(a[i].mass_flow_kg_s, b[i].mass_flow_kg_s) << a[i].id;
    EXPECT_EQ(a[i].vacuum_thrust_n, b[i].vacuum_thrust_n) << a[i].id;
    EXPECT_EQ(a[i].thrust_ratio, b[i].thrust_ratio) << a[i].id;
    EXPECT_EQ(a[i].diameter_m, b[i].diameter_m) << a[i].id;
    ASSERT_EQ(a[i].tilt.has_value(), b[i].tilt.has_value()) << a[i].id;
    if (a[i].tilt) {
      EXPECT_EQ(a[i].tilt->amplitude_rad_s, b[i].tilt->amplitude_rad_s) << a[i].id;
    }
  }
}

void expect_same_flight(const Summary& a, const Summary& b) {
  ASSERT_TRUE(a.final && b.final);
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t i = 0; i < a.stages.size(); ++i) {
    EXPECT_EQ(a.stages[i].end.speed_m_s, b.stages[i].end.speed_m_s) << a.stages[i].id;
    EXPECT_EQ(a.stages[i].end.flight_path_angle_rad, b.stages[i].end.flight_path_angle_rad) << a.stages[i].id;
    EXPECT_EQ(a.stages[i].end.altitude_m, b.stages[i].end.altitude_m) << a.stages[i].id;
    EXPECT_EQ(a.stages[i].end.range_m, b.stages[i].end.range_m) << a.stages[i].id;
    EXPECT_EQ(a.stages[i].end.mass_kg, b.stages[i].end.mass_kg) << a.stages[i].id;
  }
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A solve that converged its targets to `values` (one list per target).
Summary converged(const std::vector<std::vector<double>>& values) {
  Summary s;
  for (const auto& v : values) {
    TargetResult& t = s.targets.emplace_back();
    t.values = v;
    t.converged = true;
  }
  return s;
}

TEST(ResolvedSettings, ConvergedValuesAreAppliedAndTheTargetsGo) {
  const MissionSettings m = load_mission_file(kSource + "/missions/rally6/problem-1.yaml");
  const Summary solved = solve_mission(m);
  ASSERT_TRUE(solved.ok()) << solved.reason;
  const MissionSettings r = resolved_settings(m, solved, kFolder);
  EXPECT_EQ(r.stages[0].tilt->amplitude_rad_s, solved.targets[0].values[0]);
  EXPECT_NE(r.stages[0].tilt->amplitude_rad_s, m.stages[0].tilt->amplitude_rad_s);
  EXPECT_TRUE(r.targets.empty());
  ASSERT_TRUE(r.expect);
  EXPECT_TRUE(r.expect->targets.empty());
  EXPECT_TRUE(r.expect->final);  // the rest of expect stays: the file is a regression case
  EXPECT_EQ(r.expect->stages.size(), m.expect->stages.size());
  EXPECT_EQ(r.name, "rally6-problem-1-resolved");
  EXPECT_EQ(r.description,
            fmt::format("rally6-problem-1 resolved: burn1.tilt.amplitude = {} rad/s for flight_path_angle = 0 rad "
                        "at the end of coast2",
                        solved.targets[0].values[0]));
  // Flown again: no iteration, the same flight.
  const Summary again = solve_mission(r);
  ASSERT_TRUE(again.ok()) << again.reason;
  EXPECT_TRUE(again.targets.empty());
  expect_same_flight(solved, again);
}

TEST(ResolvedSettings, NewtonsValuesGoInTheOrderOfVary) {
  const MissionSettings m = load_mission_file(kSource + "/tests/fixtures/newton/two-tilts.yaml");
  ASSERT_EQ(m.targets.size(), 1u);
  ASSERT_EQ(m.targets[0].vary.size(), 2u);
  const StageParameter first = m.targets[0].vary[0].parameter;
  const StageParameter second = m.targets[0].vary[1].parameter;
  const MissionSettings r = resolved_settings(m, converged({{-0.0051, -0.0104}}), kFolder);
  EXPECT_EQ(r.stages[first.stage_index].tilt->amplitude_rad_s, -0.0051);
  EXPECT_EQ(r.stages[second.stage_index].tilt->amplitude_rad_s, -0.0104);
  EXPECT_EQ(r.description.find("fixture-two-tilts resolved: burn1.tilt.amplitude = -0.0051 rad/s, "
                               "burn2.tilt.amplitude = -0.0104 rad/s for flight_path_angle = 0 rad, "),
            0u)
      << r.description;
}

TEST(ResolvedSettings, AVehicleDurationDerivesTheLaterStagesAgain) {
  // A burn shortened to 110 s leaves propellant in the first stage, which rides through coast1.
  const std::string table6 = kSource + "/missions/vehicle/table6-problem-1.yaml";
  MissionSettings m = load_mission_file(table6);
  TargetSettings& t = m.targets.at(0);
  t.vary.at(0).path = "burn1.duration";
  t.vary[0].parameter = {0, StageField::duration};
  const MissionSettings r = resolved_settings(m, converged({{110.0}}), kFolder);
  ASSERT_TRUE(r.vehicle);
  EXPECT_EQ(r.vehicle->motion[0].duration_s, 110.0);
  const MissionSettings reference = load_mission_file(table6, {{"burn1.duration", "110 s"}});
  expect_same_stages(r.stages, reference.stages);
  EXPECT_GT(r.stages[1].initial_mass_kg, m.stages[1].initial_mass_kg);  // heavier than after a full burn
  // What the file holds loads to the same stages.
  const MissionSettings loaded = load_mission_text(resolved_mission_yaml(r), "r.yaml");
  expect_same_stages(loaded.stages, r.stages);
}

TEST(ResolvedSettings, AVehicleDurationTargetFliesTheSameFlight) {
  // The solve derives the stages again after each duration trial (solve_mission.cpp); the
  // resolved settings must give that flight, not one with stale masses.
  MissionSettings m = load_mission_file(kSource + "/missions/vehicle/table6-problem-1.yaml");
  m.expect.reset();
  TargetSettings& t = m.targets.at(0);
  t.vary.at(0).path = "burn1.duration";
  t.vary[0].parameter = {0, StageField::duration};
  t.vary[0].start = 100.0;
  t.second_guess = 110.0;
  t.vary[0].tolerance = 1e-9;
  t.at_stage_index = 1;
  t.goals = {{GoalKind::altitude, 40e3, 1e-3, {}}};
  const Summary solved = solve_mission(m);
  ASSERT_TRUE(solved.ok()) << solved.reason;
  const MissionSettings r = resolved_settings(m, solved, kFolder);
  const Summary again = solve_mission(load_mission_text(resolved_mission_yaml(r), "r.yaml"));
  ASSERT_TRUE(again.ok()) << again.reason;
  expect_same_flight(solved, again);
}

TEST(ResolvedSettings, ALaterBurnOfTheSameVehicleStageBurnsWhatIsLeft) {
  // The second stage burnt in two stages of motion, the first of them for a duration a target
  // solves: burn2b has no duration, so it burns all the propellant burn2a leaves, in every trial
  // as in a sweep case and a mission loaded with --set (solve/trial.h; issue 23, item 11: the
  // trials used to freeze burn2b at its loaded duration). The resolved mission flies the same.
  std::string text = file_text(kSource + "/missions/vehicle/table6-problem-1.yaml");
  text = text.substr(0, text.find("targets:"));
  const std::string burn2 = "  - id: burn2\n    vehicle_stage: second\n    intervals: 10\n";
  ASSERT_NE(text.find(burn2), std::string::npos);
  text.replace(text.find(burn2), burn2.size(),
               "  - id: burn2a\n    vehicle_stage: second\n    duration: 60 s\n    intervals: 10\n"
               "  - id: burn2b\n    vehicle_stage: second\n    intervals: 10\n");
  text += "targets:\n  - {vary: burn2a.duration, guesses: [50 s, 55 s], at: burn2a, altitude: 200 km, tolerance: 1e-9 s}\n";
  const MissionSettings m = load_mission_text(text, "split.yaml");
  const Summary solved = solve_mission(m);
  ASSERT_TRUE(solved.ok()) << solved.reason;
  ASSERT_LT(solved.targets[0].values[0], 60.0);
  const MissionSettings r = resolved_settings(m, solved, kFolder);
  EXPECT_EQ(r.stages[2].duration_s, solved.targets[0].values[0]);
  EXPECT_GT(r.stages[3].duration_s, m.stages[3].duration_s);  // burn2b burns what burn2a left
  const Summary again = solve_mission(load_mission_text(resolved_mission_yaml(r), "r.yaml"));
  ASSERT_TRUE(again.ok()) << again.reason;
  expect_same_flight(solved, again);
}

TEST(ResolvedSettings, TheCapabilityPayloadIsTheVehicles) {
  const MissionSettings m = load_mission_file(kSource + "/missions/vehicle/table6-payload-capability.yaml");
  ASSERT_TRUE(m.capability && m.expect && m.expect->capability);
  Summary s = converged({{-0.0106}});
  s.capability = CapabilityResult{4581.0, 4582.0, 100.0, {}};
  const MissionSettings r = resolved_settings(m, s, kFolder);
  EXPECT_FALSE(r.capability);
  EXPECT_FALSE(r.expect->capability);
  EXPECT_TRUE(r.expect->final);
  EXPECT_EQ(r.vehicle->payload_kg, 4581.0);
  MissionSettings reference = with_payload(m, 4581.0);  // what the search flies (payload_capability.cpp)
  reference.stages[2].tilt->amplitude_rad_s = -0.0106;
  expect_same_stages(r.stages, reference.stages);
  EXPECT_EQ(r.description.find("table6-payload-capability resolved: vehicle.payload = 4581 kg, the largest found "
                               "(to 1 kg) with a perigee altitude of at least 185200 m; burn2.tilt.amplitude = -0.0106 "
                               "rad/s for flight_path_angle = 0 rad at the end of coast2"),
            0u)
      << r.description;
}

TEST(ResolvedSettings, TableFilesAreNamedRelativeToTheFolder) {
  MissionSettings m = load_mission_file(kSource + "/tests/fixtures/good/minimal.yaml");
  m.environment.atmosphere_table_file = "/data/site/tables/atmo.csv";  // as the loader holds them: absolute
  m.environment.aerodynamics_table_file = "/data/site/aero.csv";
  const MissionSettings r = resolved_settings(m, converged({{-0.001}}), "/data/site/out/run");
  EXPECT_EQ(r.environment.atmosphere_table_file, "../../tables/atmo.csv");
  EXPECT_EQ(r.environment.aerodynamics_table_file, "../../aero.csv");
  m.environment.atmosphere_table_file.clear();  // no table: nothing to rewrite
  EXPECT_EQ(resolved_settings(m, converged({{-0.001}}), "/data").environment.atmosphere_table_file, "");
}

TEST(ResolvedSettings, TheNameStaysWithinItsLimit) {
  MissionSettings m = load_mission_file(kSource + "/tests/fixtures/good/minimal.yaml");
  m.name = std::string(128, 'a');
  const MissionSettings r = resolved_settings(m, converged({{-0.001}}), kFolder);
  EXPECT_EQ(r.name, std::string(119, 'a') + "-resolved");
  EXPECT_EQ(load_mission_text(resolved_mission_yaml(r), "r.yaml").name, r.name);  // the loader takes it
}

// An ok optimisation's summary: its optimum at `values`, one per vary path.
Summary optimised(const MissionSettings& m, const std::vector<double>& values, double objective) {
  Summary s;
  OptimizationResult& r = s.optimization.emplace();
  r.status = "optimal";
  r.objective_value = objective;
  for (std::size_t j = 0; j < values.size(); ++j) {
    const OptimizeVariable& v = m.optimize->vary[j];
    r.variables.push_back({v.path, values[j], v.min, v.max, false});
  }
  return s;
}

TEST(ResolvedSettings, TheOptimumIsAppliedTheOptimizeBlockGoesAndTheDescriptionSaysWhatWasOptimised) {
  // The optimum replaces the start values, as the optimiser wrote them; the file must not search again.
  const MissionSettings m = load_mission_file(kSource + "/tests/fixtures/good/optimize-planar.yaml");
  ASSERT_TRUE(m.optimize.has_value());
  const MissionSettings r = resolved_settings(m, optimised(m, {-0.004, 12.5}, 2500.0), kFolder);
  EXPECT_FALSE(r.optimize.has_value());
  EXPECT_EQ(r.description, "fixture-optimize resolved: optimised: maximize speed at coast1 = 2500 m/s over 2 values");
  EXPECT_EQ(r.stages[0].tilt->amplitude_rad_s, -0.004);
  EXPECT_EQ(r.stages[0].tilt->start_s, 12.5);
  const std::string yaml = resolved_mission_yaml(r);
  EXPECT_EQ(yaml.find("\noptimize:"), std::string::npos) << yaml;
  expect_same_stages(load_mission_text(yaml, "r.yaml").stages, r.stages);
  // Nor does the resolved tree write the block of a mission that still has it.
  EXPECT_EQ(resolved_mission_yaml(m).find("\noptimize:"), std::string::npos);
  // The vehicle form: the payload found is the vehicle's, its stages derived again.
  const MissionSettings vehicle = load_mission_file(kSource + "/tests/fixtures/good/optimize-vehicle.yaml");
  const MissionSettings rv = resolved_settings(vehicle, optimised(vehicle, {5000.0, -0.002}, 5000.0), kFolder);
  EXPECT_EQ(rv.description, "vehicle-fixture-optimize resolved: optimised: maximize payload = 5000 kg over 2 values");
  EXPECT_EQ(rv.vehicle->payload_kg, 5000.0);
  EXPECT_EQ(rv.stages.back().initial_mass_kg, with_payload(vehicle, 5000.0).stages.back().initial_mass_kg);
  // An optimize mission's summary without its optimum is not an ok solve of it.
  EXPECT_THROW(resolved_settings(m, converged({}), kFolder), std::logic_error);
}

TEST(ResolvedSettings, OnlyAnOkSolveOfThisMissionResolves) {
  const MissionSettings m = load_mission_file(kSource + "/tests/fixtures/good/minimal.yaml");
  Summary failed = converged({{-0.001}});
  failed.termination = Termination::max_iterations;
  EXPECT_THROW(resolved_settings(m, failed, kFolder), std::logic_error);
  EXPECT_THROW(resolved_settings(m, converged({}), kFolder), std::logic_error);
  Summary unconverged = converged({{-0.001}});
  unconverged.targets[0].converged = false;
  EXPECT_THROW(resolved_settings(m, unconverged, kFolder), std::logic_error);
}

}  // namespace
}  // namespace ascent
