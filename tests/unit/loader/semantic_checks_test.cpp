// Semantic checks, the ones a schema cannot express, beyond the one-per-class cases of
// tests/fixtures/bad/: the boundaries (what just passes, what just fails) and the kinds that
// follow another field.
//
// References: interface.md ("Rules of the flight" and the semantic checks listed there: unique
// ids, vary and at exist, at not before the varied stage, no target changes an earlier target's
// stages, guesses differ, positive durations and masses, mass positive through every burn, thrust
// above weight at lift-off, a tilt window inside its stage). The lift-off weight uses the report's
// K and R (K = 3.986012e14 m^3/s^2, R = 6378.145 km: g = 9.79828 m/s^2 at the pad); the test
// vehicles sit 1 N either side of it. Messages are compared whole.
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

using testing::edited;
using testing::error_of;
using testing::kind_of;
using testing::minimal_mission;

TEST(SemanticChecks, KindsThatFollowTheVariedValue) {
  const std::string m = minimal_mission();
  EXPECT_EQ(error_of(edited(m, "tolerance: 2e-6", "tolerance: 2e-6 s")),
            "m.yaml:28:16: targets.1.tolerance: found \"2e-6 s\" (a time), expected an angular rate like "
            "burn1.tilt.amplitude: a number in rad/s or \"<number> <unit>\" with unit rad/s, deg/s");
  EXPECT_EQ(error_of(edited(m, "tolerance: 2e-6", "tolerance: 2e-6\n    goal_tolerance: 1 m")),
            "m.yaml:29:21: targets.1.goal_tolerance: found \"1 m\" (a length), expected an angle like "
            "targets.1.flight_path_angle: a number in rad or \"<number> <unit>\" with unit rad, deg");
  const std::string ratio = edited(edited(m, "vary: burn1.tilt.amplitude", "vary: burn1.thrust_ratio"),
                                   "guesses: [-0.001, -0.005]", "guesses: [1.1, 1.2 kg]");
  EXPECT_EQ(error_of(ratio), "m.yaml:26:20: targets.1.guesses.2: found \"1.2 kg\" (a mass), expected a number like "
                             "burn1.thrust_ratio");
  EXPECT_EQ(kind_of(ratio), InputError::Kind::semantic);
  const std::string duration = edited(edited(m, "vary: burn1.tilt.amplitude", "vary: coast1.duration"),
                                      "guesses: [-0.001, -0.005]", "guesses: [10 s, 0.25 min]");
  EXPECT_EQ(load_mission_text(duration, "m.yaml").targets[0].second_guess, 15.0);
  EXPECT_EQ(error_of(edited(duration, "tolerance: 2e-6", "tolerance: 1 ms")),
            "m.yaml:28:16: targets.1.tolerance: found \"1 ms\" (unknown unit \"ms\"), expected a value of the varied "
            "value's kind: a number in SI or \"<number> <unit>\"");
}

TEST(SemanticChecks, TiltWindowsAtTheEdgeOfTheirStage) {
  const std::string m = minimal_mission();
  // Ending exactly at the stage's end fits, and so does a sum that only rounding puts past it.
  EXPECT_NO_THROW(load_mission_text(edited(m, "      start: 10 s\n      duration: 25 s", "      start: 95 s\n      duration: 25 s"), "m.yaml"));
  EXPECT_NO_THROW(load_mission_text(edited(edited(m, "      start: 10 s\n      duration: 25 s", "      start: 12.3 s\n      duration: 7.7 s"),
                                           "    duration: 120 s\n", "    duration: 20 s\n"), "m.yaml"));
  EXPECT_EQ(error_of(edited(m, "      start: 10 s\n      duration: 25 s", "      start: 95.001 s\n      duration: 25 s")),
            "m.yaml:16:14: burn1.tilt.start: found \"95.001 s\" (the window ends 120.001 s into a stage of 120 s), "
            "expected a window inside its stage, start + duration <= 120 s; start counts from the start of burn1, not "
            "from launch");
  EXPECT_EQ(error_of(edited(m, "      duration: 25 s", "      duration: 0 s")),
            "m.yaml:17:17: burn1.tilt.duration: found \"0 s\", expected a time greater than 0");
}

// The fixture flown in 3-D: the same stages over the rotating Earth from Cape Canaveral.
std::string three_d(const std::string& text) {
  return edited(text, "name: fixture\n",
                "name: fixture\nflight: {model: rotating_earth}\nlaunch_site: {latitude: 28.5 deg, azimuth: 90 deg}\n");
}

TEST(Regression, TiltStartAtLaunchWasAccepted) {
  const std::string at_launch = edited(minimal_mission(), "      start: 10 s", "      start: 0 s");
  const std::string expected =
      "m.yaml:16:14: burn1.tilt.start: found \"0 s\" (the tilt window opens at launch), expected a start after 0 "
      "s: the rocket rises vertically until the window opens, which gives the tilt a velocity to turn (with none, "
      "the first integration step would choose the trajectory)";
  EXPECT_EQ(error_of(at_launch), expected);
  EXPECT_EQ(kind_of(at_launch), InputError::Kind::semantic);
  std::string three_d_expected = expected;
  three_d_expected.replace(7, 2, "18");  // two lines more above the stage
  EXPECT_EQ(error_of(three_d(at_launch)), three_d_expected);
  // The same key given by --set is refused alike; the smallest start after launch is not.
  EXPECT_NE(error_of(minimal_mission(), {{"burn1.tilt.start", "0 s"}}).find("the tilt window opens at launch"),
            std::string::npos);
  EXPECT_EQ(error_of(edited(minimal_mission(), "      start: 10 s", "      start: 1e-3 s")), "loaded");
  // A later stage's window may open at its own start: the rocket is moving by then.
  EXPECT_EQ(error_of(edited(minimal_mission(), "    intervals: 10\n",
                            "    intervals: 10\n    tilt: {amplitude: -0.001 rad/s, start: 0 s, duration: 5 s}\n")),
            "loaded");
}

TEST(Regression, PitchOverByAltitudeAfterATiltWindowWasDropped) {
  const std::string launch = "launch:\n  pitch_over: {altitude: 130 m, flight_path_angle: 89.85 deg}\n";
  const std::string planar = minimal_mission() + launch;
  const std::string message =
      "launch.pitch_over.altitude: found \"130 m\" beside the tilt window of burn1 (which ends the vertical rise "
      "when it starts steering, and a pitch-over not yet reached then never happens), expected a pitch-over by time "
      "(launch.pitch_over.time, before every tilt window opens) in a flight that steers, or no tilt or attitude "
      "beside a pitch-over by altitude: whether an altitude comes before a window opens is known only in flight";
  EXPECT_EQ(error_of(planar), "m.yaml:30:26: " + message);
  EXPECT_EQ(kind_of(planar), InputError::Kind::semantic);
  EXPECT_EQ(error_of(three_d(minimal_mission()) + launch), "m.yaml:32:26: " + message);
  // A tilt window on a later stage ends the rise as well, if the altitude was not reached. (The
  // fixture's target varies burn1's tilt: without that tilt it goes too.)
  const std::string untilted =
      edited(minimal_mission(), "    tilt:\n      amplitude: -0.001 rad/s\n      start: 10 s\n      duration: 25 s\n", "");
  const std::string no_target = untilted.substr(0, untilted.find("targets:\n"));
  const std::string later =
      edited(no_target, "    intervals: 10\n", "    intervals: 10\n    tilt: {amplitude: -0.001 rad/s, start: 0 s, duration: 5 s}\n");
  EXPECT_NE(error_of(later + launch).find("beside the tilt window of coast1"), std::string::npos) << error_of(later + launch);
  // Without steering, or by time before the window, the pitch-over is the flight's.
  EXPECT_EQ(error_of(no_target + launch), "loaded");
  EXPECT_EQ(error_of(minimal_mission() + "launch:\n  pitch_over: {time: 5 s, flight_path_angle: 89.85 deg}\n"), "loaded");
}

TEST(SemanticChecks, MassAndThrust) {
  const std::string m = minimal_mission();
  // 400000 lb burnt in exactly 120 s: no mass left at the end.
  EXPECT_EQ(error_of(edited(m, "mass_flow: 2200 lb/s", "mass_flow: 3333.333333333334 lb/s")),
            "m.yaml:9:16: burn1.mass_flow: found \"3333.333333333334 lb/s\" (burning 181437 kg in 120 s, from 181437 "
            "kg), expected a mass flow below 1511.97 kg/s (initial_mass / duration), so that mass stays positive through "
            "the stage");
  EXPECT_EQ(error_of(edited(m, "mass_flow: 2200 lb/s", "mass_flow: -1 kg/s")),
            "m.yaml:9:16: burn1.mass_flow: found \"-1 kg/s\", expected a mass flow of 0 or more");
  EXPECT_EQ(error_of(edited(m, "    thrust_ratio: 1.15\n    diameter: 3 m\n    intervals: 40",
                            "    thrust_ratio: 0\n    diameter: 3 m\n    intervals: 40")),
            "m.yaml:11:19: burn1.thrust_ratio: found 0, expected a number greater than 0");
  // Weight at the pad: 400000 lb x K / R^2 = 1777770.1 N; sea-level thrust = vacuum / 1.15.
  const std::string lifts = edited(m, "vacuum_thrust: 665000 lbf", "vacuum_thrust: 2044436 N");
  const std::string sits = edited(m, "vacuum_thrust: 665000 lbf", "vacuum_thrust: 2044434 N");
  EXPECT_NO_THROW(load_mission_text(lifts, "m.yaml"));
  EXPECT_EQ(error_of(sits), "m.yaml:10:20: burn1.vacuum_thrust: found \"2044434 N\" (a sea-level thrust of 1777769 N with "
                            "thrust_ratio 1.15), expected a sea-level thrust above the lift-off weight 1777770 N "
                            "(initial_mass * gravitational_parameter / earth_radius^2)");
  // A coast first: no thrust at all, and the message says where the 0 came from.
  const std::string coast_first =
      "name: pad\nstages:\n  - {id: wait, duration: 1 s, initial_mass: 1 kg, diameter: 1 m, intervals: 1}\n";
  EXPECT_EQ(error_of(coast_first), "m.yaml:3:5: wait.vacuum_thrust: found 0 N (the default) (a sea-level thrust of 0 N "
                                   "with thrust_ratio 1), expected a sea-level thrust above the lift-off weight 9.79828 N "
                                   "(initial_mass * gravitational_parameter / earth_radius^2)");
}

TEST(SemanticChecks, TargetOrder) {
  const std::string m = minimal_mission();
  // at = the varied stage itself is the earliest allowed.
  EXPECT_NO_THROW(load_mission_text(edited(m, "tolerance: 2e-6", "tolerance: 2e-6\n    at: burn1"), "m.yaml"));
  // A second target may vary a stage after the first target's at.
  const std::string two = edited(m, "tolerance: 2e-6", "tolerance: 2e-6\n    at: burn1") +
                          "  - vary: coast1.duration\n    guesses: [10 s, 20 s]\n    speed: 2 km/s\n    tolerance: 1e-3\n";
  const MissionSettings loaded = load_mission_text(two, "m.yaml");
  EXPECT_EQ(loaded.targets[1].goals[0].tolerance, 1e-3);
  EXPECT_EQ(error_of(edited(two, "    at: burn1", "    at: coast1")),
            "m.yaml:30:11: targets.2.vary: found \"coast1.duration\", expected a value of a stage after coast1, where "
            "targets.1 is met: a later target must not change what an earlier one converged");
  // ListVaryFoundNothing (fixed): with a list in vary the message showed "found , expected".
  const std::string listed = edited(m, "tolerance: 2e-6", "tolerance: 2e-6\n    at: coast1") +
                             "  - vary: [coast1.duration, burn1.duration]\n    start: [10 s, 120 s]\n"
                             "    speed: 2 km/s\n    altitude: 50 km\n    tolerance: [1e-3 s, 1e-3 s]\n";
  EXPECT_EQ(error_of(listed),
            "m.yaml:30:11: targets.2.vary: found [\"coast1.duration\", \"burn1.duration\"], expected a value of a "
            "stage after coast1, where targets.1 is met: a later target must not change what an earlier one "
            "converged");
}

TEST(SemanticChecks, EnvironmentAndTolerances) {
  const std::string m = minimal_mission();
  EXPECT_EQ(error_of(edited(m, "stages:\n", "environment: {sea_level_pressure: 0 kPa}\nstages:\n")),
            "m.yaml:5:35: environment.sea_level_pressure: found \"0 kPa\", expected a pressure greater than 0");
  EXPECT_EQ(error_of(edited(m, "tolerance: 2e-6", "tolerance: 2e-6\n    goal_tolerance: 0 deg")),
            "m.yaml:29:21: targets.1.goal_tolerance: found \"0 deg\", expected an angle greater than 0");
  EXPECT_EQ(error_of(m + "expect:\n  final:\n    speed: {value: 8 km/s, rel_tolerance: -1e-4}\n"),
            "m.yaml:31:43: expect.final.speed.rel_tolerance: found -1e-4, expected a number greater than 0");
  EXPECT_EQ(error_of(m + "expect:\n  targets:\n    - {value: -0.008, tolerance: -1e-6 rad/s}\n"),
            "m.yaml:31:34: expect.targets.1.tolerance: found \"-1e-6 rad/s\", expected an angular rate greater than 0");
}

TEST(SemanticChecks, ExpectationsThatHold) {
  const std::string m = minimal_mission() +
                        "expect:\n  status: failed\n  stages:\n    coast1: {time: {value: 130 s, tolerance: 1e-9 s}}\n";
  const MissionSettings loaded = load_mission_text(m, "m.yaml");
  EXPECT_TRUE(loaded.expect->expect_failure);
  EXPECT_EQ(loaded.expect->reason_substring, "");
  EXPECT_EQ(loaded.expect->stages[0].stage_index, 1u);
  EXPECT_EQ(loaded.expect->stages[0].state.time->value, 130.0);
}

}  // namespace
}  // namespace ascent
