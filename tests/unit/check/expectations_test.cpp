// The comparison behind `ascent check`. Reference: the contract's rule (interface.md, "expect and
// ascent check"): a value passes when |got - value| <= tolerance or <= rel_tolerance * |value|;
// `status: failed` passes only on a failed solve whose reason contains `reason`. Hand-built
// summaries; numbers chosen exactly representable so that the boundaries are exact. Messages show
// lengths and speeds in km and km/s, as the summary does (values / 1000, shortest round-trip).
#include "check/expectations.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ascent {
namespace {

ExpectedValue absolute(double value, double tolerance) { return {value, tolerance, std::nullopt}; }
ExpectedValue relative(double value, double rel_tolerance) { return {value, std::nullopt, rel_tolerance}; }

MissionSettings mission() {
  MissionSettings m;
  m.name = "unit-mission";
  m.stages.resize(2);
  m.stages[0].id = "burn1";
  m.stages[1].id = "coast1";
  TargetSettings target;
  target.vary = {{"burn1.tilt.amplitude", {0, StageField::tilt_amplitude}, 0.0, 2e-6}};
  target.goals = {{GoalKind::flight_path_angle, 0.0, 1e-6, {}}};
  m.targets = {target};
  return m;
}

Summary ok_summary() {
  Summary s;
  s.mission = "unit-mission";
  s.targets.push_back({{"burn1.tilt.amplitude"}, false, {-0.0080625}, true, {1e-9}, {}});
  s.stages.push_back({"burn1", {120.0, 2000.0, 0.5, 40000.0, 30000.0, 60000.0}});
  s.stages.push_back({"coast1", {130.0, 8424.5, 0.0, 89520.0, 794000.0, 4536.0}});
  s.final = s.stages.back().end;
  return s;
}

TEST(Expectations, AbsoluteToleranceIsInclusive) {
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->speed = absolute(8424.0, 0.5);  // got 8424.5: exactly at the edge
  EXPECT_TRUE(check_expectations(expect, ok_summary(), mission()).passed);
  expect.final->speed = absolute(8424.0, 0.4375);
  EXPECT_FALSE(check_expectations(expect, ok_summary(), mission()).passed);
}

TEST(Expectations, RelativeToleranceScalesWithTheExpectedValue) {
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->altitude = relative(89600.0, 1e-3);  // allowed 89.6 m, off by 80 m
  const ExpectationResult pass = check_expectations(expect, ok_summary(), mission());
  EXPECT_TRUE(pass.passed);
  ASSERT_EQ(pass.checks.size(), 1u);
  EXPECT_DOUBLE_EQ(pass.checks[0].allowed, 89.6);
  expect.final->altitude = relative(89600.0, 1e-4);  // allowed 8.96 m
  EXPECT_FALSE(check_expectations(expect, ok_summary(), mission()).passed);
}

TEST(Expectations, EitherToleranceSuffices) {
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->range = {793000.0, 2000.0, 1e-9};  // the absolute one holds
  EXPECT_TRUE(check_expectations(expect, ok_summary(), mission()).passed);
  expect.final->range = {793000.0, 1e-9, 0.01};  // the relative one holds
  EXPECT_TRUE(check_expectations(expect, ok_summary(), mission()).passed);
  expect.final->range = {793000.0, 1e-9, 1e-9};
  EXPECT_FALSE(check_expectations(expect, ok_summary(), mission()).passed);
}

TEST(Expectations, TargetsStagesAndFinalAreAllCompared) {
  ExpectSettings expect;
  expect.targets = {{{absolute(-0.008062, 1e-6)}}};
  expect.final = ExpectedState{};
  expect.final->time = absolute(130.0, 1e-9);
  expect.final->mass = absolute(4536.0, 1e-9);
  expect.stages.push_back({0, ExpectedState{}});
  expect.stages.back().state.flight_path_angle = absolute(0.5, 1e-12);
  const ExpectationResult result = check_expectations(expect, ok_summary(), mission());
  EXPECT_TRUE(result.passed);
  ASSERT_EQ(result.checks.size(), 4u);
  EXPECT_EQ(result.checks[0].what, "targets.1");
  EXPECT_EQ(result.checks[0].unit, "rad/s");
  EXPECT_EQ(result.checks[1].what, "final.time");
  EXPECT_EQ(result.checks[2].what, "final.mass");
  EXPECT_EQ(result.checks[3].what, "stages.burn1.flight_path_angle");
  EXPECT_FALSE(result.worst.has_value());
}

TEST(Expectations, WorstMissIsTheFurthestOutsideItsOwnTolerance) {
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->speed = absolute(8414.5, 1.0);      // off by 10 m/s = 10 tolerances
  expect.final->altitude = absolute(89420.0, 50.0); // off by 100 m = 2 tolerances
  const ExpectationResult result = check_expectations(expect, ok_summary(), mission());
  EXPECT_FALSE(result.passed);
  ASSERT_TRUE(result.worst.has_value());
  EXPECT_EQ(result.worst->what, "final.speed");
  EXPECT_DOUBLE_EQ(result.worst->miss_ratio, 10.0);
  EXPECT_EQ(describe(result), "final.speed: got 8.4245 km/s, expected 8.4145 km/s ± 0.001 km/s (off by 0.01 km/s)");
}

TEST(Expectations, NonFiniteResultNeverPasses) {
  Summary summary = ok_summary();
  summary.final->speed_m_s = std::nan("");
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->speed = absolute(8424.0, 1e9);
  const ExpectationResult result = check_expectations(expect, summary, mission());
  EXPECT_FALSE(result.passed);
  EXPECT_TRUE(std::isinf(result.worst->miss_ratio));
}

TEST(Expectations, StageMissingFromTheSummaryIsAMiss) {
  Summary summary = ok_summary();
  summary.stages.pop_back();  // coast1 not flown
  ExpectSettings expect;
  expect.stages.push_back({1, ExpectedState{}});
  expect.stages.back().state.altitude = absolute(89520.0, 1.0);
  const ExpectationResult result = check_expectations(expect, summary, mission());
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(describe(result), "stages.coast1.altitude: got nothing (not in the summary), expected 89.52 km ± 0.001 km");
}

TEST(Expectations, UnexpectedFailureFailsWithItsReason) {
  Summary summary;
  summary.mission = "unit-mission";
  summary.termination = Termination::ground_impact;
  summary.reason = "ground impact in stage coast1 at t = 212.5 s";
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->speed = absolute(8424.0, 1.0);
  const ExpectationResult result = check_expectations(expect, summary, mission());
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(describe(result), "the solve failed (ground_impact): ground impact in stage coast1 at t = 212.5 s");
}

TEST(Expectations, ExpectedFailurePassesOnlyWithAMatchingReason) {
  Summary failed;
  failed.termination = Termination::mass_exhausted;
  failed.reason = "mass exhausted in stage burn2";
  ExpectSettings expect;
  expect.expect_failure = true;
  expect.reason_substring = "mass exhausted";
  const ExpectationResult pass = check_expectations(expect, failed, mission());
  EXPECT_TRUE(pass.passed);
  EXPECT_EQ(describe(pass), "failed as expected: mass exhausted in stage burn2");

  expect.reason_substring = "ground impact";
  const ExpectationResult wrong_reason = check_expectations(expect, failed, mission());
  EXPECT_FALSE(wrong_reason.passed);
  EXPECT_EQ(describe(wrong_reason), "the solve failed (mass_exhausted) as expected, but its reason "
                                    "'mass exhausted in stage burn2' does not contain 'ground impact'");

  expect.reason_substring.clear();  // any failure will do
  EXPECT_TRUE(check_expectations(expect, failed, mission()).passed);

  const ExpectationResult succeeded = check_expectations(expect, ok_summary(), mission());
  EXPECT_FALSE(succeeded.passed);
  EXPECT_EQ(describe(succeeded), "expected the solve to fail, but it succeeded");
}

TEST(Expectations, MissesReadInPlainNumbers) {
  ExpectSettings expect;
  expect.final = ExpectedState{};
  expect.final->speed = absolute(9424.0, 0.5);  // got 8424.5
  EXPECT_EQ(describe(check_expectations(expect, ok_summary(), mission())),
            "final.speed: got 8.4245 km/s, expected 9.424 km/s ± 0.0005 km/s (off by -1 km/s)");  // -0.9995 to 3 digits
  expect.final->speed = std::nullopt;
  expect.final->mass = relative(0.0, 1e-4);  // allowed 0: any miss is infinitely many tolerances
  EXPECT_EQ(describe(check_expectations(expect, ok_summary(), mission())),
            "final.mass: got 4536 kg, expected 0 kg ± 0 kg (off by 4536 kg)");  // the integer part is kept
  expect.final->mass = std::nullopt;
  expect.final->flight_path_angle = absolute(5.0e-5, 1.25e-5);  // got 0
  EXPECT_EQ(describe(check_expectations(expect, ok_summary(), mission())),
            "final.flight_path_angle: got 0 rad, expected 5e-05 rad ± 1.25e-05 rad (off by -5e-05 rad)");
}

TEST(Expectations, PassDescriptionCountsTheValues) {
  ExpectSettings expect;
  expect.targets = {{{absolute(-0.0080625, 0.0)}}};  // exact equality with no tolerance
  expect.final = ExpectedState{};
  expect.final->speed = relative(8424.5, 0.0);
  const ExpectationResult result = check_expectations(expect, ok_summary(), mission());
  EXPECT_TRUE(result.passed);
  EXPECT_EQ(describe(result), "2 values within tolerance");
}

}  // namespace
}  // namespace ascent
