// The issue #4 keys of a mission file: a target that varies a list (Newton's method: `vary` a
// list of paths, `start`, `tolerance` a list or one value, as many goals, `goal_tolerance` by goal
// key), the launch site (latitude, azimuth as one angle, a list or a range {from, to, step},
// rotation_stage) and expect.injection; and the checks that keep the two target forms apart.
// Reference: interface.md ("Several variables, several goals"; "Launch site, injection and
// orbit"; "expect and ascent check"). The range's points follow the sweep's rule n = floor((to -
// from)/step + 1e-9) + 1. Messages are compared whole; values are exact (SI conversions of the
// loader's exact factors), so == throughout.
#include <gtest/gtest.h>

#include "base/json_writer.h"
#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::edited;
using testing::error_of;
using testing::minimal_mission;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// minimal.yaml up to its targets, then `rest`.
std::string with(const std::string& rest) {
  const std::string m = minimal_mission();
  return m.substr(0, m.find("targets:")) + rest;
}

const std::string kTwoPaths =
    "targets:\n"
    "  - vary: [burn1.tilt.amplitude, burn1.tilt.duration]\n"
    "    start: [-0.001, 25 s]\n"
    "    flight_path_angle: 0.3 rad\n"
    "    altitude: 50 km\n"
    "    tolerance: [2e-6, 1e-3 s]\n";

TEST(SeveralTargets, ListFormBindsOneEntryPerPathAndGoal) {
  const MissionSettings m = load_mission_text(with(kTwoPaths), "m.yaml");
  const TargetSettings& t = m.targets.at(0);
  EXPECT_EQ(t.method, TargetMethod::newton);
  ASSERT_EQ(t.vary.size(), 2u);
  EXPECT_EQ(t.vary[0].path, "burn1.tilt.amplitude");
  EXPECT_EQ(t.vary[1].parameter.field, StageField::tilt_duration);
  EXPECT_EQ(t.vary[0].start, -0.001);
  EXPECT_EQ(t.vary[1].start, 25.0);
  EXPECT_EQ(t.vary[0].tolerance, 2e-6);
  EXPECT_EQ(t.vary[1].tolerance, 1e-3);
  ASSERT_EQ(t.goals.size(), 2u);  // in the table's order
  EXPECT_EQ(t.goals[0].kind, GoalKind::flight_path_angle);
  EXPECT_EQ(t.goals[1].kind, GoalKind::altitude);
  EXPECT_EQ(t.goals[1].value, 50000.0);
  EXPECT_EQ(t.goals[0].tolerance, 1e-6);  // the kinds' defaults
  EXPECT_EQ(t.goals[1].tolerance, 1.0);
}

TEST(SeveralTargets, GoalTolerancesByKeyAndOneToleranceOfEveryKind) {
  const MissionSettings m = load_mission_text(
      with(edited(kTwoPaths, "    tolerance: [2e-6, 1e-3 s]\n", "    tolerance: 1e-6\n    goal_tolerance: {altitude: 2 ft}\n")),
      "m.yaml");
  const TargetSettings& t = m.targets.at(0);
  EXPECT_EQ(t.vary[0].tolerance, 1e-6);  // a bare number is SI for each path
  EXPECT_EQ(t.vary[1].tolerance, 1e-6);
  EXPECT_EQ(t.goals[0].tolerance, 1e-6);
  EXPECT_EQ(t.goals[1].tolerance, 2 * 0.3048);
}

TEST(SeveralTargets, TheTwoFormsAreKeptApart) {
  EXPECT_EQ(error_of(with(edited(kTwoPaths, "    altitude: 50 km\n", ""))),
            "m.yaml:25:11: targets.1.vary: found 2 paths for 1 goal (flight_path_angle), expected as many goals (of "
            "flight_path_angle, altitude, speed, range, inertial_speed, inertial_flight_path_angle, semi_major_axis, "
            "eccentricity, inclination, perigee_altitude, apogee_altitude, mass, raan, argument_of_perigee, latitude, "
            "longitude, heading, crossrange) as paths in vary");
  EXPECT_EQ(error_of(with(edited(kTwoPaths, "start:", "guesses:"))),
            "m.yaml:26:14: targets.1.guesses: found guesses beside a list in vary, expected start: one starting value "
            "per path (guesses go with one path: the secant method)");
  EXPECT_EQ(error_of(with(edited(kTwoPaths, "    start: [-0.001, 25 s]\n", ""))),
            "m.yaml:25:11: targets.1.start: found nothing (the key is missing), expected start: one starting value per "
            "path in vary, each of its path's kind");
  EXPECT_EQ(error_of(with(edited(kTwoPaths, "[-0.001, 25 s]", "[-0.001]"))),
            "m.yaml:26:12: targets.1.start: found a list of 1 value, expected 2 starting values, one per path in vary");
  EXPECT_EQ(error_of(with(edited(kTwoPaths, "25 s]", "25 deg]"))),
            "m.yaml:26:21: targets.1.start.2: found \"25 deg\" (an angle), expected a time like burn1.tilt.duration: a "
            "number in s or \"<number> <unit>\" with unit s, min");
  EXPECT_EQ(error_of(with(edited(kTwoPaths, "burn1.tilt.duration]", "burn1.tilt.amplitude]"))),
            "m.yaml:25:34: targets.1.vary.2: found \"burn1.tilt.amplitude\" again (item 1 names it), expected a "
            "different stage value: each path once in vary");
  EXPECT_EQ(error_of(with(kTwoPaths + "    goal_tolerance: 1e-7 rad\n")),
            "m.yaml:30:21: targets.1.goal_tolerance: found one goal_tolerance for 2 goals, expected a mapping by goal "
            "key, e.g. goal_tolerance: {flight_path_angle: ..., altitude: ...}");
  EXPECT_EQ(error_of(with(kTwoPaths + "    goal_tolerance: {speed: 1 m/s}\n")),
            "m.yaml:30:29: targets.1.goal_tolerance.speed: found a tolerance for speed, which is not a goal of this "
            "target, expected tolerances only for its goals: flight_path_angle, altitude");
  EXPECT_EQ(error_of(with(edited(kTwoPaths, "1e-3 s]", "-1 s]"))),
            "m.yaml:29:23: targets.1.tolerance.2: found \"-1 s\", expected a time greater than 0");
  const std::string secant = minimal_mission();
  EXPECT_EQ(error_of(edited(secant, "guesses: [-0.001, -0.005]", "start: [-0.001]")),
            "m.yaml:26:12: targets.1.start: found start beside one path in vary, expected guesses: [x1, x2], the secant "
            "method's two trial values (start goes with a list of paths)");
  EXPECT_EQ(error_of(edited(secant, "    guesses: [-0.001, -0.005]\n", "")),
            "m.yaml:25:11: targets.1.guesses: found nothing (the key is missing), expected guesses: the two trial "
            "values that start the secant method, of the kind of burn1.tilt.amplitude");
  EXPECT_EQ(error_of(edited(secant, "tolerance: 2e-6", "tolerance: [2e-6]")),
            "m.yaml:28:16: targets.1.tolerance: found a list beside one path in vary, expected one tolerance of the "
            "kind of burn1.tilt.amplitude");
}

TEST(SeveralTargets, ExpectedValuesAreListsForAList) {
  const MissionSettings m = load_mission_text(
      with(kTwoPaths + "expect:\n  targets:\n    - {value: [-0.004, 30 s], tolerance: [1e-6, 0.5 s], rel_tolerance: 1e-3}\n"),
      "m.yaml");
  ASSERT_EQ(m.expect->targets.at(0).values.size(), 2u);
  EXPECT_EQ(m.expect->targets[0].values[1].value, 30.0);
  EXPECT_EQ(m.expect->targets[0].values[1].tolerance, 0.5);
  EXPECT_EQ(m.expect->targets[0].values[1].rel_tolerance, 1e-3);
  EXPECT_EQ(error_of(with(kTwoPaths + "expect:\n  targets:\n    - {value: -0.004, tolerance: 1e-6}\n")),
            "m.yaml:32:15: expect.targets.1.value: found one value, expected a list of 2 values, one per path of the "
            "target's vary");
  EXPECT_EQ(error_of(minimal_mission() + "expect:\n  targets:\n    - {value: [-0.001], tolerance: 1e-6}\n"),
            "m.yaml:31:15: expect.targets.1.value: found a list, expected one value, of the kind of burn1.tilt.amplitude");
}

TEST(LaunchSite, AzimuthAsOneAListOrARange) {
  const std::string m = minimal_mission();
  const MissionSettings one = load_mission_text(m + "launch_site: {latitude: 28.5 deg, azimuth: 90 deg}\n", "m.yaml");
  ASSERT_TRUE(one.launch_site.has_value());
  EXPECT_EQ(one.launch_site->latitude_rad, 28.5 * kDeg);
  EXPECT_EQ(one.launch_site->azimuth_form, AzimuthForm::value);
  EXPECT_EQ(one.launch_site->azimuths_rad, std::vector<double>{90 * kDeg});
  EXPECT_EQ(one.launch_site->rotation_stage_index, 0u);  // the default: the first stage
  const MissionSettings list =
      load_mission_text(m + "launch_site: {latitude: 28.5 deg, azimuth: [90 deg, 0.5 rad], rotation_stage: coast1}\n", "m.yaml");
  EXPECT_EQ(list.launch_site->azimuth_form, AzimuthForm::list);
  EXPECT_EQ(list.launch_site->azimuths_rad, (std::vector<double>{90 * kDeg, 0.5}));
  EXPECT_EQ(list.launch_site->rotation_stage_index, 1u);
  const MissionSettings range =
      load_mission_text(m + "launch_site: {latitude: 28.5 deg, azimuth: {from: 0 deg, to: 360 deg, step: 5 deg}}\n", "m.yaml");
  EXPECT_EQ(range.launch_site->azimuth_form, AzimuthForm::range);
  ASSERT_EQ(range.launch_site->azimuths_rad.size(), 73u);  // 360 / 5 + 1: the stop is reached
  EXPECT_EQ(range.launch_site->azimuths_rad[1], 5 * kDeg);
  EXPECT_EQ(range.launch_site->azimuth_step_rad, 5 * kDeg);
  const MissionSettings short_of_stop =
      load_mission_text(m + "launch_site: {latitude: 0 deg, azimuth: {from: 0 deg, to: 12 deg, step: 5 deg}}\n", "m.yaml");
  EXPECT_EQ(short_of_stop.launch_site->azimuths_rad.size(), 3u);  // 0, 5, 10
}

TEST(LaunchSite, InvalidSitesSayWhatToChange) {
  const std::string m = minimal_mission();
  EXPECT_EQ(error_of(m + "launch_site: {latitude: -90.0000001 deg, azimuth: 90 deg}\n"),
            "m.yaml:29:25: launch_site.latitude: found \"-90.0000001 deg\", expected a latitude from -90 deg to 90 deg");
  EXPECT_EQ(error_of(m + "launch_site: {latitude: 90 deg, azimuth: 90 deg}\n"), "loaded");
  EXPECT_EQ(error_of(m + "launch_site: {latitude: 28.5 deg, azimuth: {from: 10 deg, to: 0 deg, step: 10 deg}}\n"),
            "m.yaml:29:63: launch_site.azimuth.to: found \"0 deg\" (before from), expected an angle at or after from");
  EXPECT_EQ(error_of(m + "launch_site: {latitude: 28.5 deg, azimuth: {from: 0 deg, to: 360 deg, step: 1e-5 deg}}\n"),
            "m.yaml:29:77: launch_site.azimuth.step: found \"1e-5 deg\" (36000001 azimuths), expected a step giving at "
            "most 1000000 azimuths");
  EXPECT_EQ(error_of(m + "launch_site: {latitude: 28.5 deg, azimuth: 90 deg, rotation_stage: coast9}\n"),
            "m.yaml:29:68: launch_site.rotation_stage: found \"coast9\" (no stage coast9), expected a stage id: one of "
            "burn1, coast1");
  EXPECT_EQ(error_of(m + "launch_site: {latitude: 28.5 deg, azimuth: 90 s}\n"),
            "m.yaml:29:44: launch_site.azimuth: found \"90 s\" (a time), expected an angle: a number in rad or "
            "\"<number> <unit>\" with unit rad, deg");
  EXPECT_EQ(error_of(m + "launch_site: {latitude: 28.5 deg, azimuth: []}\n"),
            "m.yaml:29:44: launch_site.azimuth: found an empty list, expected a list of one or more values, each an "
            "angle: a number in rad or \"<number> <unit>\" with unit rad, deg");
}

TEST(LaunchSite, ExpectInjectionNeedsALaunchSite) {
  const std::string m = minimal_mission();
  const std::string expect = "expect:\n  injection: {inclination: {value: 28.5 deg, tolerance: 1e-9 deg}, orbit: closed}\n";
  const MissionSettings loaded = load_mission_text(m + "launch_site: {latitude: 28.5 deg, azimuth: 90 deg}\n" + expect, "m.yaml");
  ASSERT_TRUE(loaded.expect->injection.has_value());
  EXPECT_EQ(loaded.expect->injection->inclination->value, 28.5 * kDeg);
  EXPECT_EQ(loaded.expect->injection->orbit, "closed");
  EXPECT_FALSE(loaded.expect->injection->inertial_speed.has_value());
  EXPECT_EQ(error_of(m + expect),
            "m.yaml:30:14: expect.injection: found an expected injection without a launch_site, expected "
            "expect.injection only beside a launch_site block, which gives the injection");
}

TEST(LaunchSite, OverridesReachEveryForm) {
  const std::string m = minimal_mission() + "launch_site: {latitude: 28.5 deg, azimuth: 90 deg}\n";
  const MissionSettings range =
      load_mission_text(m, "m.yaml", {{"launch_site.azimuth", "{from: 0 deg, to: 90 deg, step: 45 deg}"}});
  EXPECT_EQ(range.launch_site->azimuths_rad.size(), 3u);
  const MissionSettings list = load_mission_text(m, "m.yaml", {{"launch_site.azimuth", "[10 deg, 20 deg]"}});
  EXPECT_EQ(list.launch_site->azimuths_rad.size(), 2u);
}

// The resolved mission writes each form back as it was written, and loads back to it.
TEST(LaunchSite, ResolvedMissionRoundTripsTheNewKeys) {
  const std::string name = "tests/fixtures/good/newton-launch-site.yaml";
  const MissionSettings m = load_mission_text(testing::read_source_file(name), name);
  JsonWriter out;
  write_resolved_mission(out, m);
  const std::string json = out.str();
  for (const char* piece : {"\"start\": [", "\"goal_tolerance\": {", "\"azimuth\": {", "\"step\": 0.7853981633974483",
                            "\"rotation_stage\": \"burn1\"", "\"orbit\": \"suborbital\""}) {
    EXPECT_NE(json.find(piece), std::string::npos) << piece << " is not in\n" << json;
  }
  const MissionSettings again = load_mission_text(json, "resolved.json");
  ASSERT_TRUE(again.launch_site.has_value());
  EXPECT_EQ(again.launch_site->azimuths_rad, m.launch_site->azimuths_rad);
  EXPECT_EQ(again.launch_site->azimuth_form, AzimuthForm::range);
  EXPECT_EQ(again.targets.at(0).method, TargetMethod::newton);
  EXPECT_EQ(again.targets[0].goals[1].tolerance, 0.5);
  EXPECT_EQ(again.expect->targets.at(0).values[1].tolerance, 1.0);
  JsonWriter out_again;
  write_resolved_mission(out_again, again);
  EXPECT_EQ(out_again.str(), json);
}

}  // namespace
}  // namespace ascent
