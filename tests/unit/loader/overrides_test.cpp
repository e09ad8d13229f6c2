// --set PATH=VALUE: applied to the YAML tree before validation, VALUE read as YAML, errors named
// by the override (file "--set", no line), unknown paths with a suggestion, blocks created only
// whole.
//
// Reference: interface.md ("Paths": the path forms; "--set may create a block only by giving all
// its required fields"; "Commands": VALUE is read as a YAML scalar, so burn1.duration="130 s"
// works). Values are exact (SI conversions of decimal inputs by powers of ten or by 60), so == is
// the comparison; messages are compared whole.
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::error_of;
using testing::kind_of;
using testing::minimal_mission;

MissionSettings load_with(std::vector<Override> overrides) {
  return load_mission_text(minimal_mission(), "m.yaml", overrides);
}

TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const Override o = parse_override("burn1.duration=130 s");
  EXPECT_EQ(o.path, "burn1.duration");
  EXPECT_EQ(o.value, "130 s");
  EXPECT_EQ(parse_override("description=a=b").value, "a=b");
  EXPECT_EQ(parse_override("description=").value, "");
}

TEST(ParseOverride, NeedsAnEqualsAndAPath) {
  try {
    parse_override("burn1.duration");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--set: found \"burn1.duration\" (no \"=\"), expected PATH=VALUE, such as burn1.duration=\"130 s\"");
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.line(), 0);
  }
  try {
    parse_override("=130 s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--set: found \"=130 s\" (no path before \"=\"), expected PATH=VALUE, such as burn1.duration=\"130 s\"");
  }
}

TEST(Overrides, ValuesAreYamlScalars) {
  // Durations of at most 120 s: a longer burn1 would end lighter than coast1 begins.
  EXPECT_EQ(load_with({{"burn1.duration", "110 s"}}).stages[0].duration_s, 110.0);
  EXPECT_EQ(load_with({{"burn1.duration", "\"1.5 min\""}}).stages[0].duration_s, 90.0);
  // (Not the tilt amplitude, which the target varies: a --set of it is an input error, below.)
  EXPECT_EQ(load_with({{"burn1.thrust_ratio", "1.2"}}).stages[0].thrust_ratio, 1.2);
  EXPECT_EQ(load_with({{"burn1.intervals", "010"}}).stages[0].intervals, 10);
  EXPECT_EQ(load_with({{"name", "other"}}).name, "other");
  EXPECT_EQ(load_with({{"description", "yes"}}).description, "yes");
  const MissionSettings m = load_with({{"targets.1.guesses", "[-0.002, -0.003 rad/s]"}, {"targets.1.max_iterations", "7"}});
  EXPECT_EQ(m.targets[0].vary[0].start, -0.002);
  EXPECT_EQ(m.targets[0].second_guess, -0.003);
  EXPECT_EQ(m.targets[0].max_iterations, 7);
}

TEST(Overrides, TheLastOfOnePathWins) {
  EXPECT_EQ(load_with({{"burn1.duration", "soon"}, {"burn1.duration", "115 s"}}).stages[0].duration_s, 115.0);
}

TEST(Overrides, BlocksWithoutRequiredKeysAreImplied) {
  const MissionSettings m = load_with({{"environment.atmosphere", "vacuum"}});
  EXPECT_EQ(m.environment.atmosphere, AtmosphereModel::vacuum);
  EXPECT_EQ(m.environment.aerodynamics, AerodynamicsModel::rally6);
  EXPECT_EQ(m.environment.earth_radius_m, 6378145.0);
}

TEST(Overrides, BlocksWithRequiredKeysAreCreatedWhole) {
  const MissionSettings m =
      load_with({{"coast1.tilt", "{amplitude: -0.001, start: 1 s, duration: 5 s}"}, {"coast1.tilt.start", "2 s"}});
  ASSERT_TRUE(m.stages[1].tilt.has_value());
  EXPECT_EQ(m.stages[1].tilt->amplitude_rad_s, -0.001);
  EXPECT_EQ(m.stages[1].tilt->start_s, 2.0);
  EXPECT_EQ(m.stages[1].tilt->duration_s, 5.0);

  EXPECT_EQ(error_of(minimal_mission(), {{"coast1.tilt.amplitude", "-0.001"}}),
            "--set: coast1.tilt.amplitude: found no tilt block to set it in (coast1.tilt is missing), expected the block "
            "created whole, with every required key: --set 'coast1.tilt={amplitude: ..., start: ..., duration: ...}'");
  EXPECT_EQ(error_of(minimal_mission(), {{"coast1.tilt", "{amplitude: -0.001}"}}),
            "--set: coast1.tilt.start: found nothing (the key is missing), expected a time: a number in s or \"<number> "
            "<unit>\" with unit s, min");
}

TEST(Overrides, ErrorsInAValueNameTheOverride) {
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.duration", "soon"}}),
            "--set: burn1.duration: found \"soon\", expected a time: a number in s or \"<number> <unit>\" with unit s, min");
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.duration", ""}}),
            "--set: burn1.duration: found no value, expected a time: a number in s or \"<number> <unit>\" with unit s, min");
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.duration", "[1, 2"}}),
            "--set: burn1.duration: found invalid YAML (end of sequence flow not found), expected a YAML value, such as "
            "130 s or {amplitude: -0.001, start: 10 s, duration: 25 s}");
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.duration", "1\n---\n2"}}),
            "--set: burn1.duration: found several YAML documents, expected one value");
  EXPECT_EQ(error_of(minimal_mission(), {{"name", "caf\xFF"}}),
            "--set: name: found the byte 0xFF, which is not UTF-8, expected UTF-8 text");
  // A semantic error an override causes points at the override too.
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.tilt.start", "110 s"}}),
            "--set: burn1.tilt.start: found \"110 s\" (the window ends 135 s into a stage of 120 s), expected a window "
            "inside its stage, start + duration <= 120 s; start counts from the start of burn1, not from launch");
}

TEST(Overrides, UnknownPathsAreSuggestedAPath) {
  const std::string expected =
      "expected a path to a value of this mission: STAGE_ID.FIELD, STAGE_ID.tilt.FIELD, STAGE_ID.attitude.pitch.N, "
      "STAGE_ID.attitude.heading.N, environment.FIELD, integrator.FIELD, launch_site.FIELD, targets.N.FIELD (N from 1), vehicle.payload, vehicle.STAGE_ID.FIELD, capability.FIELD, name or "
      "description";
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.duraton", "5 s"}}),
            "--set: found the path \"burn1.duraton\", which this mission does not have, " + expected +
                " (did you mean burn1.duration?)");
  EXPECT_EQ(error_of(minimal_mission(), {{"burn9.duration", "5 s"}}),
            "--set: found the path \"burn9.duration\", which this mission does not have, " + expected +
                " (did you mean burn1.duration?)");
  EXPECT_EQ(error_of(minimal_mission(), {{"targets.2.vary", "burn1.duration"}}),
            "--set: found the path \"targets.2.vary\", which this mission does not have, " + expected +
                " (did you mean targets.1.vary?)");
  EXPECT_EQ(error_of(minimal_mission(), {{"environment.atmosphere.model", "x"}}),
            "--set: found the path \"environment.atmosphere.model\", which this mission does not have, " + expected +
                " (did you mean environment.atmosphere?)");
  // A whole stage is not a value; nothing is near enough to suggest.
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1", "{}"}}),
            "--set: found the path \"burn1\", which this mission does not have, " + expected);
}

// Issue 11, item 8: the target's first trial overwrote the set value, so the --set did nothing.
// The message is compared whole: it must name the target and the place of its vary (line 25,
// column 11 of tests/fixtures/good/minimal.yaml).
TEST(Regression, SetOfAVariedPathIsAnInputError) {
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.tilt.amplitude", "-0.006"}}),
            "m.yaml:25:11: targets.1.vary: found burn1.tilt.amplitude, which --set burn1.tilt.amplitude also sets: "
            "targets.1 solves for it, so the set value would be overwritten, expected a --set of a value no target "
            "varies (to start targets.1 elsewhere, --set targets.1.guesses)");
  EXPECT_EQ(kind_of(minimal_mission(), {{"burn1.tilt.amplitude", "-0.006"}}), InputError::Kind::semantic);
  // A path of the same stage that no target varies is still an ordinary override.
  EXPECT_EQ(load_with({{"burn1.tilt.start", "12 s"}}).stages[0].tilt->start_s, 12.0);
  // Newton's form: each path of the list is checked, and the hint names its `start`.
  const std::string newton = testing::edited(minimal_mission(), "vary: burn1.tilt.amplitude\n    guesses: [-0.001, -0.005]\n    flight_path_angle: 0.3 rad\n    tolerance: 2e-6",
                                             "vary: [burn1.tilt.amplitude, burn1.duration]\n    start: [-0.001, 120 s]\n"
                                             "    flight_path_angle: 0.3 rad\n    altitude: 40 km\n    tolerance: [2e-6, 1e-6]");
  ASSERT_EQ(error_of(newton), "loaded");
  EXPECT_EQ(error_of(newton, {{"burn1.duration", "121 s"}}),
            "m.yaml:25:11: targets.1.vary: found burn1.duration, which --set burn1.duration also sets: targets.1 "
            "solves for it, so the set value would be overwritten, expected a --set of a value no target varies (to "
            "start targets.1 elsewhere, --set targets.1.start)");
}

// Issue 11, item 15: the text report shows a goal in the unit it was written in, so binding keeps
// that unit beside the SI value (a bare number has none).
TEST(Regression, AGoalKeepsTheUnitItWasWrittenIn) {
  const MissionSettings m = load_with({{"targets.1.flight_path_angle", "40 deg"}});
  EXPECT_EQ(m.targets[0].goals[0].written_unit, "deg");
  EXPECT_EQ(m.targets[0].goals[0].value, 40.0 * (3.14159265358979323846 / 180.0));
  EXPECT_EQ(load_with({{"targets.1.flight_path_angle", "0.3"}}).targets[0].goals[0].written_unit, "");
}

TEST(Overrides, StageIdsCannotBeSet) {
  EXPECT_EQ(error_of(minimal_mission(), {{"burn1.id", "main"}}),
            "--set: burn1.id: found an override of the id that names burn1, expected a path to a value (ids name the "
            "paths, so --set cannot change them)");
}

}  // namespace
}  // namespace ascent
