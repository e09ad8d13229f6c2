// expect's keys of the 3-D model (interface.md, "3-D flight over a rotating Earth": outputs gain
// latitude, longitude, heading, crossrange, inertial speed; the injection raan, argument of
// perigee, true anomaly). A planar flight leaves them NaN, as does a 3-D one where they are
// undefined (a vertical heading, a circular orbit's perigee): such a value never passes, and the
// message says "undefined" rather than printing a NaN.
#include "check/expectations.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace ascent {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MissionSettings mission() {
  MissionSettings m;
  m.stages.resize(1);
  m.stages[0].id = "burn1";
  return m;
}

Summary summary(double heading_rad) {
  Summary s;
  StateRecord end{120.0, 2000.0, 0.5, 40000.0, 30000.0, 60000.0};
  end.latitude_rad = 0.5;
  end.longitude_rad = -1.25;
  end.heading_rad = heading_rad;
  end.crossrange_m = 125.0;
  end.inertial_speed_m_s = 2400.0;
  s.stages.push_back({"burn1", end});
  s.final = end;
  Injection injection;
  injection.raan_rad = 0.25;
  injection.argument_of_perigee_rad = kNaN;
  injection.true_anomaly_rad = 0.75;
  s.injections.push_back(injection);
  return s;
}

TEST(ThreeDExpectations, EachKeyIsComparedWithItsStateValue) {
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->latitude = ExpectedValue{0.5, 0.0, std::nullopt};
  expect.final->longitude = ExpectedValue{-1.25, 0.0, std::nullopt};
  expect.final->heading = ExpectedValue{1.5, 0.0, std::nullopt};
  expect.final->crossrange = ExpectedValue{125.0, 0.0, std::nullopt};
  expect.final->inertial_speed = ExpectedValue{2400.0, 0.0, std::nullopt};
  expect.injection = ExpectedInjection{};
  expect.injection->raan = ExpectedValue{0.25, 0.0, std::nullopt};
  expect.injection->true_anomaly = ExpectedValue{0.75, 0.0, std::nullopt};
  const ExpectationResult result = check_expectations(expect, summary(1.5), mission());
  EXPECT_TRUE(result.passed) << describe(result);
  EXPECT_EQ(result.checks.size(), 7u);
  expect.final->crossrange = ExpectedValue{120.0, 1.0, std::nullopt};
  EXPECT_EQ(describe(check_expectations(expect, summary(1.5), mission())),
            "final.crossrange: got 0.125 km, expected 0.12 km ± 0.001 km (off by 0.005 km)");
}

TEST(ThreeDExpectations, AnUndefinedValueFailsAndSaysSo) {
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->heading = ExpectedValue{1.5, 10.0, std::nullopt};
  const ExpectationResult result = check_expectations(expect, summary(kNaN), mission());
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(describe(result), "final.heading: got undefined (NaN), expected 1.5 rad ± 10 rad");
  ExpectSettings perigee;
  perigee.injection = ExpectedInjection{};
  perigee.injection->argument_of_perigee = ExpectedValue{0.0, 7.0, std::nullopt};
  EXPECT_EQ(describe(check_expectations(perigee, summary(1.5), mission())),
            "injection.argument_of_perigee: got undefined (NaN), expected 0 rad ± 7 rad");
}

// Review finding: a heading of 359.9 deg against an expected 0.1 deg was 359.8 deg off; on a circle
// it is 0.2 deg off, the shorter way round (longitude, heading, inertial azimuth, raan, argument
// of perigee, true anomaly).
TEST(Regression, ExpectedAnglesOnACircleMissTheShorterWayRound) {
  constexpr double kDeg = M_PI / 180.0;
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->heading = ExpectedValue{0.1 * kDeg, 0.25 * kDeg, std::nullopt};
  EXPECT_TRUE(check_expectations(expect, summary(359.9 * kDeg), mission()).passed);
  expect.final->heading = ExpectedValue{0.1 * kDeg, 0.1 * kDeg, std::nullopt};
  const ExpectationResult missed = check_expectations(expect, summary(359.9 * kDeg), mission());
  EXPECT_FALSE(missed.passed);
  EXPECT_NEAR(missed.worst->off, -0.2 * kDeg, 1e-12);
  // A line is no circle: 2 pi of crossrange is 2 pi off.
  expect.final = ExpectedState{};
  expect.final->crossrange = ExpectedValue{125.0 - 2.0 * M_PI, 1.0, std::nullopt};
  EXPECT_FALSE(check_expectations(expect, summary(1.5), mission()).passed);
}

}  // namespace
}  // namespace ascent
