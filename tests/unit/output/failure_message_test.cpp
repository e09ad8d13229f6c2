// The one-line failure message. Reference: the brief's example line
// "rally6-problem-1: flight failed in stage burn2 at t = 212.5 s: mass exhausted".
#include "output/failure_message.h"

#include <gtest/gtest.h>

namespace ascent {
namespace {

TEST(FailureMessage, EmptyWhenOk) {
  Summary summary;
  summary.mission = "m";
  EXPECT_EQ(failure_message(summary), "");
}

TEST(FailureMessage, FlightFailureNamesStageTimeAndReason) {
  Summary summary;
  summary.mission = "rally6-problem-1";
  summary.termination = Termination::mass_exhausted;
  summary.reason = "mass exhausted";
  summary.failed_stage = "burn2";
  summary.failed_time_s = 212.5;
  EXPECT_EQ(failure_message(summary), "rally6-problem-1: flight failed in stage burn2 at t = 212.5 s: mass exhausted");
}

TEST(FailureMessage, FlightFailureWithoutPlaceOmitsIt) {
  Summary summary;
  summary.mission = "m";
  summary.termination = Termination::non_finite_state;
  summary.reason = "the state became non-finite";
  EXPECT_EQ(failure_message(summary), "m: flight failed: the state became non-finite");
}

TEST(FailureMessage, TargetFailureNamesTheFirstUnconvergedTarget) {
  Summary summary;
  summary.mission = "m";
  summary.termination = Termination::max_iterations;
  summary.reason = "no convergence in 1 secant updates";
  summary.targets.push_back({{"burn1.tilt.amplitude"}, false, {-0.008}, true, {1e-9}, {}});
  summary.targets.push_back({{"burn2.tilt.amplitude"}, false, {-0.002}, false, {0.3}, {}});
  EXPECT_EQ(failure_message(summary), "m: target 2 (burn2.tilt.amplitude) failed: no convergence in 1 secant updates");
}

TEST(FailureMessage, MissingReasonFallsBackToTheTerminationName) {
  Summary summary;
  summary.mission = "m";
  summary.termination = Termination::goal_missed;
  EXPECT_EQ(failure_message(summary), "m: solve failed: goal_missed");
}

}  // namespace
}  // namespace ascent
