// `ascent check` on the issue #4 expectations: a target that varies a list expects a list
// (targets.N.1, targets.N.2, ...), and expect.injection compares the summary's injection (the
// first launch azimuth), the orbit as a word. Reference: interface.md ("expect and ascent
// check": "its value has the kind of that target's vary (a list for several)", "expect.injection
// takes the injection keys"). Values are hand-picked; a value passes when |got - value| <= the
// larger of tolerance and rel_tolerance |value|.
#include <gtest/gtest.h>

#include "check/expectations.h"

namespace ascent {
namespace {

MissionSettings mission() {
  MissionSettings m;
  m.stages.resize(2);
  m.stages[0].id = "burn1";
  m.stages[1].id = "burn2";
  TargetSettings t;
  t.method = TargetMethod::newton;
  t.vary = {{"burn1.tilt.amplitude", {0, StageField::tilt_amplitude}, -0.006, 1e-9},
            {"burn2.tilt.amplitude", {1, StageField::tilt_amplitude}, -0.007, 1e-9}};
  t.goals = {{GoalKind::flight_path_angle, 0.0, 1e-6, {}}, {GoalKind::altitude, 185200.0, 1.0, {}}};
  m.targets = {t};
  return m;
}

Summary summary() {
  Summary s;
  TargetResult r;
  r.vary_paths = {"burn1.tilt.amplitude", "burn2.tilt.amplitude"};
  r.several = true;
  r.values = {-0.0051, -0.0104};
  r.converged = true;
  r.residuals = {0.0, 0.0};
  s.targets = {r};
  Injection i;
  i.inertial_speed_m_s = 8244.0;
  i.inclination_rad = 0.5;
  i.orbit = OrbitKind::closed;
  s.injections = {i};
  return s;
}

ExpectedValue within(double value, double tolerance) { return {value, tolerance, std::nullopt}; }

TEST(InjectionExpectations, ListTargetsAreComparedValueByValue) {
  ExpectSettings e;
  e.targets = {{{within(-0.0051, 1e-6), within(-0.0100, 1e-6)}}};
  const ExpectationResult r = check_expectations(e, summary(), mission());
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_EQ(r.checks[0].what, "targets.1.1");
  EXPECT_TRUE(r.checks[0].passed);
  EXPECT_EQ(r.checks[1].what, "targets.1.2");
  EXPECT_FALSE(r.checks[1].passed);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(describe(r), "targets.1.2: got -0.0104 rad/s, expected -0.01 rad/s ± 1e-06 rad/s (off by -0.0004 rad/s)");
}

TEST(InjectionExpectations, InjectionKeysAndTheOrbit) {
  ExpectSettings e;
  ExpectedInjection injection;
  injection.inertial_speed = within(8246.0, 3.0);
  injection.inclination = within(0.5, 1e-12);
  injection.orbit = "closed";
  e.injection = injection;
  ExpectationResult r = check_expectations(e, summary(), mission());
  EXPECT_TRUE(r.passed) << describe(r);
  ASSERT_EQ(r.checks.size(), 3u);
  EXPECT_EQ(r.checks[0].what, "injection.inertial_speed");
  EXPECT_EQ(r.checks[0].unit, "m/s");

  e.injection->orbit = "suborbital";
  r = check_expectations(e, summary(), mission());
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(describe(r), "injection.orbit: got closed, expected suborbital");
}

TEST(InjectionExpectations, AbsentInjectionFails) {
  ExpectSettings e;
  ExpectedInjection injection;
  injection.inertial_speed = within(8246.0, 3.0);
  injection.orbit = "closed";
  e.injection = injection;
  Summary s = summary();
  s.injections.clear();
  const ExpectationResult r = check_expectations(e, s, mission());
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(describe(r), "injection.inertial_speed: got nothing (not in the summary), expected 8.246 km/s ± 0.003 km/s");
}

}  // namespace
}  // namespace ascent
