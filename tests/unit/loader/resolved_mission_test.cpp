// The resolved mission: every default filled in, SI, the mission file's own keys; loaded again it
// gives the same settings, and written again the same text.
//
// Reference: interface.md ("summary.json": mission_resolved, "every default filled in, every
// override applied"). The round trip must be exact: numbers are written shortest round-trip
// (fmt), so reading them back gives the same doubles, and == is the comparison throughout.
#include <gtest/gtest.h>

#include "base/json_writer.h"
#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

std::string resolved(const MissionSettings& m) {
  JsonWriter out;
  write_resolved_mission(out, m);
  return out.str();
}

void expect_same(const std::optional<ExpectedValue>& a, const std::optional<ExpectedValue>& b, const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (!a) return;
  EXPECT_EQ(a->value, b->value) << what;
  EXPECT_EQ(a->tolerance, b->tolerance) << what;
  EXPECT_EQ(a->rel_tolerance, b->rel_tolerance) << what;
}

void expect_same(const ExpectedState& a, const ExpectedState& b, const std::string& what) {
  expect_same(a.time, b.time, what + ".time");
  expect_same(a.speed, b.speed, what + ".speed");
  expect_same(a.flight_path_angle, b.flight_path_angle, what + ".flight_path_angle");
  expect_same(a.altitude, b.altitude, what + ".altitude");
  expect_same(a.range, b.range, what + ".range");
  expect_same(a.mass, b.mass, what + ".mass");
}

// Every field of the settings but `source` (the name the text was loaded under).
void expect_same(const MissionSettings& a, const MissionSettings& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.environment.gravitational_parameter_m3_s2, b.environment.gravitational_parameter_m3_s2);
  EXPECT_EQ(a.environment.earth_radius_m, b.environment.earth_radius_m);
  EXPECT_EQ(a.environment.sea_level_pressure_pa, b.environment.sea_level_pressure_pa);
  EXPECT_EQ(a.environment.atmosphere, b.environment.atmosphere);
  EXPECT_EQ(a.environment.aerodynamics, b.environment.aerodynamics);
  EXPECT_EQ(a.integrator.method, b.integrator.method);
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t i = 0; i < a.stages.size(); ++i) {
    const StageSettings& s = a.stages[i];
    const StageSettings& t = b.stages[i];
    EXPECT_EQ(s.id, t.id);
    EXPECT_EQ(s.duration_s, t.duration_s) << s.id;
    EXPECT_EQ(s.initial_mass_kg, t.initial_mass_kg) << s.id;
    EXPECT_EQ(s.mass_flow_kg_s, t.mass_flow_kg_s) << s.id;
    EXPECT_EQ(s.vacuum_thrust_n, t.vacuum_thrust_n) << s.id;
    EXPECT_EQ(s.thrust_ratio, t.thrust_ratio) << s.id;
    EXPECT_EQ(s.diameter_m, t.diameter_m) << s.id;
    EXPECT_EQ(s.intervals, t.intervals) << s.id;
    ASSERT_EQ(s.tilt.has_value(), t.tilt.has_value()) << s.id;
    if (s.tilt) {
      EXPECT_EQ(s.tilt->amplitude_rad_s, t.tilt->amplitude_rad_s) << s.id;
      EXPECT_EQ(s.tilt->start_s, t.tilt->start_s) << s.id;
      EXPECT_EQ(s.tilt->duration_s, t.tilt->duration_s) << s.id;
    }
  }
  ASSERT_EQ(a.targets.size(), b.targets.size());
  for (std::size_t i = 0; i < a.targets.size(); ++i) {
    const TargetSettings& s = a.targets[i];
    const TargetSettings& t = b.targets[i];
    EXPECT_EQ(s.method, t.method);
    ASSERT_EQ(s.vary.size(), t.vary.size());
    for (std::size_t j = 0; j < s.vary.size(); ++j) {
      EXPECT_EQ(s.vary[j].path, t.vary[j].path);
      EXPECT_EQ(s.vary[j].parameter.stage_index, t.vary[j].parameter.stage_index);
      EXPECT_EQ(s.vary[j].parameter.field, t.vary[j].parameter.field);
      EXPECT_EQ(s.vary[j].start, t.vary[j].start);
      EXPECT_EQ(s.vary[j].tolerance, t.vary[j].tolerance);
    }
    EXPECT_EQ(s.second_guess, t.second_guess);
    EXPECT_EQ(s.at_stage_index, t.at_stage_index);
    ASSERT_EQ(s.goals.size(), t.goals.size());
    for (std::size_t j = 0; j < s.goals.size(); ++j) {
      EXPECT_EQ(s.goals[j].kind, t.goals[j].kind);
      EXPECT_EQ(s.goals[j].value, t.goals[j].value);
      EXPECT_EQ(s.goals[j].tolerance, t.goals[j].tolerance);
    }
    EXPECT_EQ(s.max_iterations, t.max_iterations);
  }
  ASSERT_EQ(a.expect.has_value(), b.expect.has_value());
  if (!a.expect) return;
  const ExpectSettings& e = *a.expect;
  const ExpectSettings& f = *b.expect;
  ASSERT_EQ(e.targets.size(), f.targets.size());
  for (std::size_t i = 0; i < e.targets.size(); ++i) {
    ASSERT_EQ(e.targets[i].values.size(), f.targets[i].values.size());
    for (std::size_t j = 0; j < e.targets[i].values.size(); ++j) {
      expect_same(e.targets[i].values[j], f.targets[i].values[j], "expect.targets");
    }
  }
  ASSERT_EQ(e.final.has_value(), f.final.has_value());
  if (e.final) expect_same(*e.final, *f.final, "expect.final");
  ASSERT_EQ(e.stages.size(), f.stages.size());
  for (std::size_t i = 0; i < e.stages.size(); ++i) {
    EXPECT_EQ(e.stages[i].stage_index, f.stages[i].stage_index);
    expect_same(e.stages[i].state, f.stages[i].state, "expect.stages");
  }
  EXPECT_EQ(e.expect_failure, f.expect_failure);
  EXPECT_EQ(e.reason_substring, f.reason_substring);
}

class ResolvedMission : public ::testing::TestWithParam<const char*> {};

TEST_P(ResolvedMission, LoadsBackToTheSameSettings) {
  const std::string name = std::string("tests/fixtures/good/") + GetParam();
  const MissionSettings original = load_mission_text(testing::read_source_file(name), name);
  const std::string json = resolved(original);
  const MissionSettings again = load_mission_text(json, "resolved.json");
  expect_same(original, again);
  EXPECT_EQ(resolved(again), json);
}

INSTANTIATE_TEST_SUITE_P(GoodFixtures, ResolvedMission,
                         ::testing::Values("full.yaml", "minimal.yaml", "contract-example.yaml"));

TEST(ResolvedMissionText, DefaultsFilledInAndOverridesApplied) {
  const MissionSettings m =
      load_mission_text(testing::minimal_mission(), "m.yaml", {{"burn1.duration", "2 min"}, {"environment.atmosphere", "vacuum"}});
  const std::string json = resolved(m);
  for (const char* piece : {"\"description\": \"\"", "\"gravitational_parameter\": 398601200000000",
                            "\"atmosphere\": \"vacuum\"", "\"method\": \"rk4\"", "\"duration\": 120,",
                            "\"initial_mass\": 181436.948", "\"mass_flow\": 0,", "\"vacuum_thrust\": 0,",
                            "\"at\": \"coast1\"", "\"max_iterations\": 50", "\"goal_tolerance\": 1e-06",
                            "\"guesses\": [\n        -0.001,\n        -0.005\n      ]"}) {
    EXPECT_NE(json.find(piece), std::string::npos) << piece << " is not in\n" << json;
  }
  EXPECT_EQ(json.find("expect"), std::string::npos);
  EXPECT_EQ(json.find("\"tilt\"", json.find("coast1")), std::string::npos) << "a coast without a tilt window gained one";
}

}  // namespace
}  // namespace ascent
