// The 3-D model's keys, from the YAML to the settings. References: interface.md, "3-D flight over
// a rotating Earth" and "Launch site, injection and orbit": flight: {model: rotating_earth};
// environment.rotation_rate (default 7.292116e-5 rad/s) and j2; launch_site.longitude; a stage's
// attitude tables (pitch required, heading optional, nodes [stage time, angle], at least two,
// times >= 0 and strictly increasing, nodes past the stage's end allowed); node angles are paths
// STAGE_ID.attitude.pitch.N and STAGE_ID.attitude.heading.N (N from 1) for --set, --vary and
// vary:. The values below are the fixture's, converted by hand (deg * pi / 180). Each rule the
// loader refuses has its bad fixture (tests/fixtures/bad/README.md, BadFixtures); here are the
// boundaries on either side of them.
#include <gtest/gtest.h>

#include <cmath>

#include "loader/load_mission.h"
#include "loader/number_paths.h"
#include "loader/range_check.h"
#include "loader/mission_yaml.h"
#include "loader_test_support.h"
#include "solve/stage_parameter.h"
#include "vehicle/derive_stages.h"

namespace ascent {
namespace {

using testing::edited;
using testing::error_of;

constexpr double kDeg = M_PI / 180.0;
const std::string kFixture = "tests/fixtures/good/rotating-earth-attitude.yaml";

std::string fixture() { return testing::read_source_file(kFixture); }
MissionSettings loaded(const std::string& text, const std::vector<Override>& overrides = {}) {
  return load_mission_text(text, "m.yaml", overrides);
}

TEST(RotatingEarth, TheFixturesKeysReachTheSettings) {
  const MissionSettings m = loaded(fixture());
  EXPECT_EQ(m.flight.model, FlightModel::rotating_earth);
  EXPECT_EQ(m.environment.rotation_rate_rad_s, 7.292115e-5);
  EXPECT_EQ(m.environment.j2, 1.08263e-3);
  ASSERT_TRUE(m.launch_site.has_value());
  EXPECT_EQ(m.launch_site->longitude_rad, -80.6 * kDeg);
  ASSERT_TRUE(m.stages[0].attitude.has_value());
  const AttitudeSettings& a = *m.stages[0].attitude;
  ASSERT_EQ(a.pitch.size(), 4u);
  EXPECT_EQ(a.pitch[2].time_s, 60.0);
  EXPECT_EQ(a.pitch[2].angle_rad, 45 * kDeg);
  ASSERT_EQ(a.heading.size(), 2u);
  EXPECT_EQ(a.heading[1].angle_rad, 95 * kDeg);
  EXPECT_FALSE(m.stages[1].attitude.has_value());
  ASSERT_TRUE(m.stages[2].attitude.has_value());
  EXPECT_TRUE(m.stages[2].attitude->heading.empty());  // the launch azimuth throughout
  EXPECT_EQ(m.stages[2].attitude->pitch[1].time_s, 200.0);  // past the stage's 100 s: allowed
}

TEST(RotatingEarth, DefaultsAreTheContracts) {
  const MissionSettings planar = loaded(testing::minimal_mission());
  EXPECT_EQ(planar.flight.model, FlightModel::planar);
  EXPECT_EQ(planar.environment.rotation_rate_rad_s, 7.292116e-5);
  EXPECT_EQ(planar.environment.j2, 0.0);
  const MissionSettings m = loaded(edited(fixture(), "  longitude: -80.6 deg\n", ""));
  EXPECT_EQ(m.launch_site->longitude_rad, 0.0);
}

TEST(RotatingEarth, NodeAnglesAreNumberPaths) {
  const MissionSettings m = loaded(fixture());
  const auto pitch = loader::find_number_path(m, "burn1.attitude.pitch.3");
  ASSERT_TRUE(pitch.has_value());
  EXPECT_EQ(pitch->read(m), 45 * kDeg);
  EXPECT_EQ(pitch->field->unit, units::Kind::angle);
  EXPECT_TRUE(pitch->in_stage());
  EXPECT_EQ(pitch->stage_index(), 0u);
  EXPECT_EQ(loader::find_number_path(m, "burn1.attitude.heading.2")->read(m), 95 * kDeg);
  for (const char* absent : {"burn1.attitude.pitch.5", "burn1.attitude.pitch.0", "burn2.attitude.heading.1",
                             "coast1.attitude.pitch.1", "burn1.attitude.pitch", "burn1.attitude.pitch.1.time"}) {
    EXPECT_FALSE(loader::find_number_path(m, absent).has_value()) << absent;
  }
  MissionSettings changed = m;
  pitch->write(changed, 0.5);
  EXPECT_EQ(changed.stages[0].attitude->pitch[2].angle_rad, 0.5);
  EXPECT_EQ(changed.stages[0].attitude->pitch[2].time_s, 60.0);  // a node's time is no path
}

TEST(RotatingEarth, SetTakesANodesAngleAndTheLaunchSite) {
  const MissionSettings m = loaded(fixture(), {{"burn1.attitude.pitch.3", "40 deg"},
                                               {"burn1.attitude.heading.1", "1.5"},
                                               {"launch_site.azimuth", "100 deg"},
                                               {"launch_site.longitude", "10 deg"}});
  EXPECT_EQ(m.stages[0].attitude->pitch[2].angle_rad, 40 * kDeg);
  EXPECT_EQ(m.stages[0].attitude->pitch[2].time_s, 60.0);
  EXPECT_EQ(m.stages[0].attitude->heading[0].angle_rad, 1.5);
  EXPECT_EQ(m.launch_site->azimuths_rad, std::vector<double>{100 * kDeg});
  EXPECT_EQ(m.launch_site->longitude_rad, 10 * kDeg);
  EXPECT_EQ(error_of(fixture(), {{"burn1.attitude.pitch.3", "40 s"}}),
            "--set: burn1.attitude.pitch.3: found \"40 s\" (a time), expected an angle: a "
            "number in rad or \"<number> <unit>\" with unit rad, deg");
  EXPECT_NE(error_of(fixture(), {{"burn1.attitude.pitch.5", "40 deg"}}).find("which this mission does not have"),
            std::string::npos);
  // A whole table may be set, and is checked as the file's.
  const MissionSettings table = loaded(fixture(), {{"burn2.attitude.heading", "[[0 s, 80 deg], [50 s, 85 deg]]"}});
  EXPECT_EQ(table.stages[2].attitude->heading.size(), 2u);
}

TEST(RotatingEarth, OneAzimuthIsANumberPathAListIsNot) {
  const MissionSettings one = loaded(fixture());
  const auto azimuth = loader::find_number_path(one, "launch_site.azimuth");
  ASSERT_TRUE(azimuth.has_value());
  EXPECT_EQ(azimuth->read(one), 90 * kDeg);
  EXPECT_EQ(azimuth->field->unit, units::Kind::angle);
  MissionSettings changed = one;
  azimuth->write(changed, 30 * kDeg);
  EXPECT_EQ(changed.launch_site->azimuths_rad, std::vector<double>{30 * kDeg});
  const std::string planar_list =
      testing::minimal_mission() + "launch_site: {latitude: 28.5 deg, azimuth: [90 deg, 0.5 rad]}\n";
  const MissionSettings list = loaded(planar_list);
  EXPECT_EQ(list.launch_site->azimuths_rad, (std::vector<double>{90 * kDeg, 0.5}));
  EXPECT_FALSE(loader::find_number_path(list, "launch_site.azimuth").has_value());
}

TEST(RotatingEarth, ATargetVariesANode) {
  const std::string text = fixture() +
                           "targets:\n  - vary: burn1.attitude.pitch.3\n    guesses: [45 deg, 40 deg]\n"
                           "    at: coast1\n    inclination: 30 deg\n    tolerance: 1e-9 rad\n"
                           "  - vary: [burn2.attitude.pitch.1, burn2.attitude.pitch.2]\n    start: [15 deg, 0 deg]\n"
                           "    altitude: 200 km\n    eccentricity: 0\n    tolerance: 1e-9\n";
  const MissionSettings m = loaded(text);
  const StageParameter& p = m.targets[0].vary[0].parameter;
  EXPECT_EQ(p.stage_index, 0u);
  EXPECT_EQ(p.field, StageField::attitude_pitch);
  EXPECT_EQ(p.node, 2u);
  EXPECT_EQ(m.targets[0].vary[0].start, 45 * kDeg);
  EXPECT_EQ(m.targets[1].vary[1].parameter.node, 1u);
  EXPECT_EQ(get_stage_parameter(m.stages[0], p), 45 * kDeg);
  MissionSettings changed = m;
  set_stage_parameter(changed.stages[0], p, 0.25);
  EXPECT_EQ(changed.stages[0].attitude->pitch[2].angle_rad, 0.25);
  // A --set of a node a target varies is an error, as of any value a target varies (the contract's
  // --set: "a path that a target or `optimize` varies is an input error"), named at the vary.
  EXPECT_EQ(error_of(text, {{"burn1.attitude.pitch.3", "44 deg"}}),
            "m.yaml:44:11: targets.1.vary: found burn1.attitude.pitch.3, which --set burn1.attitude.pitch.3 also "
            "sets: targets.1 solves for it, so the set value would be overwritten, expected a --set of a value no "
            "target varies (to start targets.1 elsewhere, --set targets.1.guesses)");
  // A node the target does not vary may be set.
  EXPECT_EQ(error_of(text, {{"burn1.attitude.pitch.2", "44 deg"}}), "loaded");
  // The resolved mission names the node again.
  EXPECT_NE(resolved_mission_yaml((m)).find("vary: burn1.attitude.pitch.3\n"), std::string::npos);
}

TEST(RotatingEarth, AVariedNodeMustExist) {
  const auto target = [](const std::string& path) {
    return "targets:\n  - vary: " + path + "\n    guesses: [45 deg, 40 deg]\n    at: burn2\n    altitude: 200 km\n"
           "    tolerance: 1e-9 rad\n";
  };
  EXPECT_EQ(error_of(fixture() + target("burn1.attitude.pitch.5")),
            "m.yaml:44:11: targets.1.vary: found \"burn1.attitude.pitch.5\" (burn1's pitch table has 4 nodes), "
            "expected a node of the table: burn1.attitude.pitch.N with N from 1 to 4");
  EXPECT_EQ(error_of(fixture() + target("burn2.attitude.heading.1")),
            "m.yaml:44:11: targets.1.vary: found \"burn2.attitude.heading.1\" (burn2 has no heading table), expected "
            "a value the stage has: give burn2 an attitude block with a heading table to vary its nodes");
  EXPECT_EQ(error_of(fixture() + target("coast1.attitude.pitch.1")),
            "m.yaml:44:11: targets.1.vary: found \"coast1.attitude.pitch.1\" (coast1 has no pitch table), expected "
            "a value the stage has: give coast1 an attitude block with a pitch table to vary its nodes");
  // Node numbers are written as paths count: from 1, without leading zeros (a shape error).
  EXPECT_NE(error_of(fixture() + target("burn1.attitude.pitch.0")).find("expected a path to a stage value"),
            std::string::npos);
  EXPECT_NE(error_of(fixture() + target("burn1.attitude.pitch.01")).find("expected a path to a stage value"),
            std::string::npos);
}

TEST(RotatingEarth, BoundariesOfTheRules) {
  // Latitudes strictly inside (-90, 90) in 3-D; the planar model's Eq. (25)-(26) keeps the poles.
  EXPECT_EQ(error_of(edited(fixture(), "latitude: 28.5 deg", "latitude: -89.999 deg")), "loaded");
  EXPECT_NE(error_of(edited(fixture(), "latitude: 28.5 deg", "latitude: -90 deg")), "loaded");
  EXPECT_EQ(error_of(testing::minimal_mission() + "launch_site: {latitude: 90 deg, azimuth: 90 deg}\n"), "loaded");
  // Node times: 0 allowed; equal times are not increasing; at least 1 us apart (issue 23, item 9).
  EXPECT_EQ(error_of(edited(fixture(), "[[0 s, 15 deg], [200 s, 0 deg]]", "[[0 s, 15 deg], [1e-6 s, 0 deg]]")),
            "loaded");
  EXPECT_NE(error_of(edited(fixture(), "[[0 s, 15 deg], [200 s, 0 deg]]", "[[0 s, 15 deg], [1e-9 s, 0 deg]]")),
            "loaded");
  EXPECT_EQ(error_of(edited(fixture(), "[[0 s, 15 deg], [200 s, 0 deg]]", "[[1 s, 15 deg], [1 s, 0 deg]]")),
            "m.yaml:42:31: burn2.attitude.pitch.2: found [\"1 s\", \"0 deg\"] (not after node 1's \"1 s\"), expected "
            "node times strictly increasing: a time after \"1 s\"");
  // A node is a pair; a table of no node is empty.
  EXPECT_EQ(error_of(edited(fixture(), "[[0 s, 15 deg], [200 s, 0 deg]]", "[[0 s, 15 deg], [200 s]]")),
            "m.yaml:42:30: burn2.attitude.pitch.2: found a list of 1 values, expected a node [time, angle]: a time: a "
            "number in s or \"<number> <unit>\" with unit s, min and an angle: a number in rad or \"<number> "
            "<unit>\" with unit rad, deg");
  EXPECT_EQ(testing::kind_of(edited(fixture(), "[[0 s, 15 deg], [200 s, 0 deg]]", "[]")), InputError::Kind::shape);
  // heading is optional, pitch is not.
  EXPECT_NE(error_of(edited(fixture(), "      pitch: [[0 s, 15 deg], [200 s, 0 deg]]\n",
                            "      heading: [[0 s, 15 deg], [200 s, 0 deg]]\n")).find("burn2.attitude.pitch: found nothing"),
            std::string::npos);
  // The classic gravity-turn start is allowed in 3-D, but not where the first stage's attitude
  // table steers from launch: no vertical rise is left for it to end (review finding).
  EXPECT_EQ(error_of(fixture() + "launch:\n  pitch_over: {altitude: 130 m, flight_path_angle: 89.85 deg}\n"),
            "m.yaml:44:15: launch.pitch_over: found a pitch-over with an attitude table on burn1, the first stage, "
            "which steers from launch: there is no vertical rise to end, expected launch.pitch_over only where the "
            "flight starts with a vertical rise");
  // rotation_rate 0 is allowed (the planar flight, in 3-D); a negative one is not.
  EXPECT_EQ(error_of(edited(fixture(), "rotation_rate: 7.292115e-5 rad/s", "rotation_rate: 0 rad/s")), "loaded");
  EXPECT_EQ(error_of(edited(fixture(), "rotation_rate: 7.292115e-5 rad/s", "rotation_rate: -1e-5 rad/s")),
            "m.yaml:9:18: environment.rotation_rate: found \"-1e-5 rad/s\", expected an angular rate of 0 or more");
  EXPECT_EQ(error_of(edited(fixture(), "longitude: -80.6 deg", "longitude: 180 deg")), "loaded");
  EXPECT_EQ(error_of(edited(fixture(), "longitude: -80.6 deg", "longitude: 180.001 deg")),
            "m.yaml:13:14: launch_site.longitude: found \"180.001 deg\", expected a longitude from -180 deg to 180 deg");
}

TEST(RotatingEarth, GoalsByModel) {
  const std::string planar = testing::minimal_mission();
  const std::string site = "launch_site: {latitude: 28.5 deg, azimuth: 90 deg}\n";
  // An injection goal in the planar model with a launch site whose rotation stage has flown by `at`.
  EXPECT_EQ(error_of(edited(planar, "flight_path_angle: 0.3 rad", "inclination: 30 deg") + site), "loaded");
  // The 3-D model's goals in the 3-D model.
  EXPECT_EQ(error_of(fixture() + "targets:\n  - vary: burn1.attitude.pitch.3\n    guesses: [45 deg, 40 deg]\n"
                                 "    raan: 10 deg\n    tolerance: 1e-9 rad\n"),
            "loaded");
  EXPECT_NE(error_of(edited(planar, "flight_path_angle: 0.3 rad", "heading: 90 deg") + site)
                .find("targets.1.heading: found \"90 deg\" (heading, a goal of flight: rotating_earth only)"),
            std::string::npos);
}

TEST(RotatingEarth, RangeCheckRefusesAPoleIn3D) {
  MissionSettings m = loaded(fixture());
  EXPECT_EQ(loader::settings_out_of_range(m), "");
  m.launch_site->latitude_rad = M_PI / 2;
  EXPECT_EQ(loader::settings_out_of_range(m),
            "launch_site.latitude 1.5707963267948966 rad is not a latitude between -90 deg and 90 deg, both excluded");
  m.flight.model = FlightModel::planar;
  m.stages[0].attitude.reset();
  m.stages[2].attitude.reset();
  EXPECT_EQ(loader::settings_out_of_range(m), "");
  MissionSettings times = loaded(fixture());
  times.stages[0].attitude->pitch[0].time_s = -1.0;
  EXPECT_EQ(loader::settings_out_of_range(times), "burn1: pitch time -1 s is negative");
}

TEST(RotatingEarth, ExpectTakesThe3DKeys) {
  const MissionSettings m = loaded(fixture() +
                                   "expect:\n  final:\n    latitude: {value: 28 deg, tolerance: 1 deg}\n"
                                   "    longitude: {value: -75 deg, tolerance: 1 deg}\n"
                                   "    heading: {value: 95 deg, tolerance: 1 deg}\n"
                                   "    crossrange: {value: 0 km, tolerance: 10 km}\n"
                                   "    inertial_speed: {value: 7.8 km/s, rel_tolerance: 1e-3}\n"
                                   "  stages:\n    burn1:\n      heading: {value: 90 deg, tolerance: 1 deg}\n"
                                   "  injection:\n    raan: {value: 10 deg, tolerance: 1 deg}\n"
                                   "    argument_of_perigee: {value: 20 deg, tolerance: 1 deg}\n"
                                   "    true_anomaly: {value: 30 deg, tolerance: 1 deg}\n");
  const ExpectSettings& e = *m.expect;
  EXPECT_EQ(e.final->latitude->value, 28 * kDeg);
  EXPECT_EQ(e.final->longitude->value, -75 * kDeg);
  EXPECT_EQ(e.final->heading->value, 95 * kDeg);
  EXPECT_EQ(e.final->crossrange->tolerance, 10000.0);
  EXPECT_EQ(e.final->inertial_speed->value, 7800.0);
  EXPECT_EQ(e.stages[0].state.heading->value, 90 * kDeg);
  EXPECT_EQ(e.injection->raan->value, 10 * kDeg);
  EXPECT_EQ(e.injection->argument_of_perigee->value, 20 * kDeg);
  EXPECT_EQ(e.injection->true_anomaly->value, 30 * kDeg);
  // Written back, and read back the same (the resolved mission keeps expect).
  const MissionSettings back = load_mission_text(resolved_mission_yaml((m)), "r.yaml");
  EXPECT_EQ(back.expect->injection->true_anomaly->value, 30 * kDeg);
  EXPECT_EQ(back.expect->final->crossrange->value, 0.0);
}

TEST(RotatingEarth, VehicleFormCarriesAttitudeAsItCarriesTilt) {
  std::string vehicle = testing::read_source_file("tests/fixtures/good/vehicle.yaml");
  const auto burn = vehicle.find("    tilt:\n");
  ASSERT_NE(burn, std::string::npos);
  const auto tilt_end = vehicle.find("duration:", vehicle.find("start:", burn));
  const auto line_end = vehicle.find('\n', tilt_end);
  vehicle.replace(burn, line_end + 1 - burn, "    attitude:\n      pitch: [[0 s, 90 deg], [100 s, 30 deg]]\n");
  vehicle = edited(vehicle, "stages:\n  - id:", "flight: {model: rotating_earth}\nlaunch_site: {latitude: 28.5 deg, "
                                               "azimuth: 90 deg}\nstages:\n  - id:");
  std::string text = vehicle;
  // Targets of the fixture vary the tilt it no longer has: keep the stages, drop the targets.
  const auto targets = text.find("\ntargets:");
  if (targets != std::string::npos) text = text.substr(0, targets + 1);
  const MissionSettings m = loaded(text);
  ASSERT_TRUE(m.vehicle.has_value());
  std::size_t with_attitude = 0;
  for (const StageSettings& s : m.stages) with_attitude += s.attitude ? 1 : 0;
  EXPECT_EQ(with_attitude, 1u);
  EXPECT_FALSE(derived_from_vehicle(StageField::attitude_pitch));
  EXPECT_FALSE(derived_from_vehicle(StageField::attitude_heading));
}

TEST(RotatingEarth, ResolvedFilesOfPlanarMissionsLeaveThe3DKeysOut) {
  const std::string planar = resolved_mission_yaml((loaded(testing::minimal_mission() +
                                                               "launch_site: {latitude: 28.5 deg, azimuth: 90 deg}\n")));
  for (const char* key : {"flight:", "rotation_rate:", "j2:", "longitude:"}) {
    EXPECT_EQ(planar.find(key), std::string::npos) << key << " in\n" << planar;
  }
  EXPECT_NE(planar.find("rotation_stage: burn1"), std::string::npos) << planar;
  // Not at their defaults, they are part of the mission, planar or not.
  const std::string rate = resolved_mission_yaml((
      loaded(testing::minimal_mission() + "environment: {rotation_rate: 0 rad/s}\n")));
  EXPECT_NE(rate.find("rotation_rate: 0\n"), std::string::npos) << rate;
  const std::string three_d = resolved_mission_yaml((loaded(fixture())));
  for (const char* piece : {"flight:\n  model: rotating_earth\n", "j2: 0.00108263\n", "longitude: -1.40", "azimuth: 1.57",
                            "pitch: [[0, 1.5707963267948966], [10, 1.5707963267948966], [60, 0.7853981633974483], "}) {
    EXPECT_NE(three_d.find(piece), std::string::npos) << piece << " not in\n" << three_d;
  }
  EXPECT_EQ(three_d.find("rotation_stage"), std::string::npos) << three_d;
}

}  // namespace
}  // namespace ascent
