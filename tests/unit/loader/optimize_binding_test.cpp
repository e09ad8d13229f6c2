// The optimize block bound into OptimizeSettings (loader/optimize_binding.h): SI everywhere, the
// defaults the field table declares, and the checks only binding can make.
//
// References: tests/fixtures/good/optimize-*.yaml, whose values convert by the contract's exact
// factors (1 deg = pi/180 rad, 1 lb = 0.45359237 kg, 1 km = 1000 m, 1 kPa = 1000 Pa,
// 1 g = 9.80665 m/s^2); the defaults are the contract's (slsqp, 1e-9, 20000; a constraint's
// tolerance the goal's default goal_tolerance, or 1e-6 of a limit). Exact comparisons (==) are
// of values the loader computes in one multiplication; the rest are to 1 ulp-scale (1e-15 rel).
#include <gtest/gtest.h>

#include <cmath>

#include "loader/load_mission.h"
#include "loader_test_support.h"

namespace ascent {
namespace {

constexpr double kDeg = M_PI / 180.0;

MissionSettings fixture(const char* name, const std::vector<Override>& overrides = {}) {
  return load_mission_file(std::string(ASCENT_SOURCE_DIR) + "/tests/fixtures/good/" + name, overrides);
}

std::string planar() { return testing::read_source_file("tests/fixtures/good/optimize-planar.yaml"); }

TEST(OptimizeBinding, PlanarFixtureInSi) {
  const MissionSettings m = fixture("optimize-planar.yaml");
  ASSERT_TRUE(m.optimize.has_value());
  EXPECT_TRUE(m.targets.empty());
  const OptimizeSettings& o = *m.optimize;
  EXPECT_TRUE(o.objective.maximize);
  EXPECT_EQ(o.objective.kind, ObjectiveKind::goal);
  EXPECT_EQ(o.objective.goal, GoalKind::speed);
  EXPECT_EQ(o.objective.at_stage_index, 1u);
  ASSERT_EQ(o.vary.size(), 2u);
  EXPECT_EQ(o.vary[0].path, "burn1.tilt.amplitude");
  EXPECT_EQ(o.vary[0].start, -0.001);
  EXPECT_EQ(o.vary[0].min, -0.02);
  EXPECT_EQ(o.vary[0].max, 0.0);
  EXPECT_EQ(o.vary[1].path, "burn1.tilt.start");
  EXPECT_EQ(o.vary[1].min, 5.0);
  EXPECT_EQ(o.vary[1].max, 20.0);
  ASSERT_EQ(o.constraints.size(), 4u);
  using Form = OptimizeConstraint::Form;
  EXPECT_EQ(o.constraints[0].form, Form::equal);
  EXPECT_EQ(o.constraints[0].goal, GoalKind::flight_path_angle);
  EXPECT_EQ(o.constraints[0].value, 0.3);
  EXPECT_EQ(o.constraints[0].tolerance, 1e-4);
  EXPECT_EQ(o.constraints[1].form, Form::bounded);
  EXPECT_EQ(o.constraints[1].goal, GoalKind::altitude);
  EXPECT_EQ(o.constraints[1].at_stage_index, 1u);  // the last stage, by default
  EXPECT_EQ(o.constraints[1].min, 20000.0);
  EXPECT_FALSE(o.constraints[1].max.has_value());
  EXPECT_EQ(o.constraints[1].tolerance, 1.0);  // altitude's default goal_tolerance, 1 m
  EXPECT_EQ(o.constraints[2].form, Form::limit);
  EXPECT_EQ(o.constraints[2].limit, FlightLimit::max_dynamic_pressure);
  EXPECT_EQ(o.constraints[2].value, 60000.0);
  EXPECT_DOUBLE_EQ(o.constraints[2].tolerance, 0.06);  // 1e-6 of the limit
  EXPECT_EQ(o.constraints[3].limit, FlightLimit::max_acceleration);
  EXPECT_EQ(o.constraints[3].value, 6 * 9.80665);
  EXPECT_EQ(o.constraints[3].tolerance, 0.01 * 9.80665);  // "0.01 g": of the limit's kind, not grams
  EXPECT_EQ(o.method, OptimizeMethod::slsqp);
  EXPECT_EQ(o.tolerance, 1e-8);
  EXPECT_EQ(o.max_evaluations, 5000);
}

TEST(OptimizeBinding, RotatingEarthFixtureWithAttitudeNodes) {
  const MissionSettings m = fixture("optimize-rotating-earth.yaml");
  const OptimizeSettings& o = *m.optimize;
  EXPECT_EQ(o.objective.kind, ObjectiveKind::final_mass);
  EXPECT_EQ(o.objective.at_stage_index, 2u);
  ASSERT_EQ(o.vary.size(), 4u);
  EXPECT_EQ(o.vary[0].path, "burn1.attitude.pitch.3");
  EXPECT_NEAR(o.vary[0].start, 45 * kDeg, 1e-15);
  EXPECT_NEAR(o.vary[0].max, 70 * kDeg, 1e-15);
  EXPECT_EQ(o.vary[2].path, "burn2.duration");
  EXPECT_EQ(o.vary[2].min, 60.0);
  EXPECT_EQ(o.vary[3].path, "launch_site.azimuth");
  EXPECT_NEAR(o.vary[3].min, 80 * kDeg, 1e-15);
  ASSERT_EQ(o.constraints.size(), 3u);
  EXPECT_EQ(o.constraints[0].min, 150000.0);
  EXPECT_EQ(o.constraints[0].max, 400000.0);
  EXPECT_NEAR(o.constraints[1].tolerance, 0.01 * kDeg, 1e-18);
  EXPECT_EQ(o.constraints[2].goal, GoalKind::crossrange);
  EXPECT_EQ(o.constraints[2].max, 50000.0);
  EXPECT_EQ(o.method, OptimizeMethod::ipopt);
  EXPECT_EQ(o.tolerance, 1e-9);  // the default
  EXPECT_EQ(o.max_evaluations, 2000);
}

TEST(OptimizeBinding, VehicleFixtureMaximisesThePayload) {
  const MissionSettings m = fixture("optimize-vehicle.yaml");
  const OptimizeSettings& o = *m.optimize;
  EXPECT_EQ(o.objective.kind, ObjectiveKind::payload);
  EXPECT_TRUE(o.objective.maximize);
  EXPECT_EQ(o.vary[0].path, "vehicle.payload");
  EXPECT_EQ(o.vary[0].start, 10000 * 0.45359237);
  EXPECT_EQ(o.vary[0].max, 30000 * 0.45359237);
  EXPECT_EQ(o.constraints[0].tolerance, 1e-4);
  EXPECT_EQ(o.constraints[1].min, 7000.0);
  EXPECT_EQ(o.constraints[1].tolerance, 1e-3);  // speed's default goal_tolerance, 1e-3 m/s
  EXPECT_EQ(o.max_evaluations, 20000);          // the default
}

TEST(OptimizeBinding, DefaultsOfAMinimalBlock) {
  const std::string text = testing::edited(
      planar(), planar().substr(planar().find("optimize:")),
      "optimize:\n  minimize: final_time\n  vary:\n    - {path: burn1.duration, start: 120 s, min: 2 min, max: 130 s}\n");
  const MissionSettings m = load_mission_text(text, "m.yaml");
  const OptimizeSettings& o = *m.optimize;
  EXPECT_FALSE(o.objective.maximize);
  EXPECT_EQ(o.objective.kind, ObjectiveKind::final_time);
  EXPECT_EQ(o.vary[0].min, 120.0);
  EXPECT_TRUE(o.constraints.empty());
  EXPECT_EQ(o.method, OptimizeMethod::slsqp);
  EXPECT_EQ(o.tolerance, 1e-9);
  EXPECT_EQ(o.max_evaluations, 20000);
}

TEST(OptimizeBinding, AGoalObjectiveDefaultsToTheLastStage) {
  const std::string text = testing::edited(planar(), "  maximize: speed\n  at: coast1\n", "  minimize: mass\n");
  const OptimizeSettings o = *load_mission_text(text, "m.yaml").optimize;
  EXPECT_EQ(o.objective.kind, ObjectiveKind::goal);
  EXPECT_EQ(o.objective.goal, GoalKind::mass);
  EXPECT_EQ(o.objective.at_stage_index, 1u);
}

TEST(OptimizeBinding, ThePayloadIsOnlyMaximised) {
  const std::string vehicle = testing::read_source_file("tests/fixtures/good/optimize-vehicle.yaml");
  EXPECT_EQ(testing::error_of(testing::edited(vehicle, "maximize: payload", "minimize: payload")),
            "m.yaml:42:13: optimize.minimize: found \"payload\" minimised, expected maximize: payload (the largest "
            "payload the vehicle carries), or minimize final_mass, final_time or a goal");
}

TEST(OptimizeBinding, KindsFollowThePath) {
  // A start of another kind than its path's number, and a tolerance of another kind than its goal.
  EXPECT_NE(testing::error_of(testing::edited(planar(), "start: 10 s, min: 5 s", "start: 10 deg, min: 5 s"))
                .find("optimize.vary.2.start: found \"10 deg\" (an angle), expected a time like burn1.tilt.start"),
            std::string::npos);
  EXPECT_NE(testing::error_of(testing::edited(planar(), "tolerance: 1e-4 rad}", "tolerance: 1 km}"))
                .find("optimize.constraints.1.tolerance: found \"1 km\" (a length), expected an angle like "
                      "optimize.constraints.1.flight_path_angle"),
            std::string::npos);
  // g is a gram where a mass belongs.
  EXPECT_NE(testing::error_of(testing::edited(planar(), "max_acceleration: 6 g,", "max_acceleration: 6 kg,"))
                .find("optimize.constraints.4.max_acceleration: found \"6 kg\" (a mass), expected an acceleration"),
            std::string::npos);
}

TEST(OptimizeBinding, SetOfAVariedPathIsRefused) {
  // As for a target's vary: the optimiser would overwrite the value set.
  const std::string message = testing::error_of(planar(), {{"burn1.tilt.start", "12 s"}});
  EXPECT_NE(message.find("optimize.vary.2.path: found burn1.tilt.start, which --set burn1.tilt.start also sets"),
            std::string::npos)
      << message;
  // Another value of the same stage is fine, and so is the variable's own start.
  EXPECT_EQ(testing::error_of(planar(), {{"burn1.tilt.duration", "20 s"}}), "loaded");
  const MissionSettings m = load_mission_text(planar(), "m.yaml", {{"optimize.vary.2.start", "12 s"}});
  EXPECT_EQ(m.optimize->vary[1].start, 12.0);
}

TEST(OptimizeBinding, LimitsTakeNoStageAndAPositiveValue) {
  EXPECT_NE(testing::error_of(testing::edited(planar(), "{max_dynamic_pressure: 60 kPa}", "{at: burn1, max_dynamic_pressure: 60 kPa}"))
                .find("optimize.constraints.3.at: found \"burn1\" beside max_dynamic_pressure, expected no at"),
            std::string::npos);
  EXPECT_NE(testing::error_of(testing::edited(planar(), "{max_dynamic_pressure: 60 kPa}", "{max_dynamic_pressure: 0 kPa}"))
                .find("expected a pressure greater than 0"),
            std::string::npos);
  EXPECT_NE(testing::error_of(testing::edited(planar(), "tolerance: 0.01 g}", "tolerance: 0 g}"))
                .find("optimize.constraints.4.tolerance: found \"0 g\", expected an acceleration greater than 0"),
            std::string::npos);
}

TEST(OptimizeBinding, AnOrbitGoalNeedsALaunchSiteInThePlanarModel) {
  const std::string message =
      testing::error_of(testing::edited(planar(), "{altitude: {min: 20 km}}", "{perigee_altitude: {min: 20 km}}"));
  EXPECT_NE(message.find("optimize.constraints.2.perigee_altitude: found a bounded goal (perigee_altitude, measured on the injection)"), std::string::npos) << message;
  EXPECT_NE(message.find("without a launch_site"), std::string::npos) << message;
}


TEST(OptimizeBinding, MoreEqualitiesThanVariablesIsRefused) {
  // NLopt refused the third equality on two variables and dropped every equality, silently: the
  // solve ran without them and ended "infeasible" after thousands of flights.
  const std::string three = testing::edited(planar(), "{altitude: {min: 20 km}}",
                                            "{altitude: 50 km, tolerance: 1 km}\n    - {at: burn1, speed: 2 km/s}");
  const std::string message = testing::error_of(three);
  EXPECT_NE(message.find("optimize.constraints.3: found 3 equality constraints with 2 variables to vary"),
            std::string::npos)
      << message;
  // Two on two is solvable.
  EXPECT_EQ(testing::error_of(testing::edited(planar(), "{altitude: {min: 20 km}}", "{altitude: 50 km, tolerance: 1 km}")),
            "loaded");
}

}  // namespace
}  // namespace ascent
