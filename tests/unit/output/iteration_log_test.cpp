// The live iteration log. Reference: the line shapes of the brief and of the 1979 listing
// (`XN EQ. ..., YO EQ. ...`), with hand-picked numbers; ten significant digits.
#include "output/iteration_log.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ascent {
namespace {

const double none = std::nan("");

TEST(IterationLog, FirstGuessShowsValueAndResidual) {
  EXPECT_EQ(format_trial_lines({0, 1, {-0.001}, {1.2613}, none}, "burn1.tilt.amplitude"),
            std::vector<std::string>{"targets.1 burn1.tilt.amplitude  trial 1: value -0.001, residual 1.2613"});
}

TEST(IterationLog, SecondGuessAlsoShowsTheFirstSecantIterate) {
  EXPECT_EQ(format_trial_lines({0, 2, {-0.005}, {0.5201}, -0.0066051209}, "burn1.tilt.amplitude"),
            (std::vector<std::string>{"targets.1 burn1.tilt.amplitude  trial 2: value -0.005, residual 0.5201",
                                      "targets.1 burn1.tilt.amplitude  XN EQ. -0.0066051209, YO EQ. 0.5201"}));
}

TEST(IterationLog, LaterTrialsAreTheListingsLine) {
  EXPECT_EQ(format_trial_lines({1, 3, {-0.0066}, {0.3612}, -0.0070123456789}, "burn2.duration"),
            std::vector<std::string>{"targets.2 burn2.duration  XN EQ. -0.007012345679, YO EQ. 0.3612"});
}

TEST(IterationLog, TrialWithoutANextIterateShowsItsValue) {
  // The converged value flown once more, or a trial that failed without saying why (NaN residual).
  EXPECT_EQ(format_trial_lines({0, 7, {-0.0080681}, {1.5e-7}, none}, "burn1.tilt.amplitude"),
            std::vector<std::string>{"targets.1 burn1.tilt.amplitude  trial 7: value -0.0080681, residual 1.5e-07"});
  EXPECT_EQ(format_trial_lines({0, 4, {-0.02}, {none}, none}, "burn1.tilt.amplitude"),
            std::vector<std::string>{"targets.1 burn1.tilt.amplitude  trial 4: value -0.02, residual nan"});
}

TEST(IterationLog, FailedTrialSaysWhyAndWhereTheSolverStepsBack) {
  const std::string why = "flight failed in stage coast2 at t = 238 s: ground impact (altitude -0.5 km, speed 1 km/s)";
  EXPECT_EQ(format_trial_lines({0, 2, {-0.005}, {none}, -0.003, why}, "burn1.tilt.amplitude"),
            std::vector<std::string>{"targets.1 burn1.tilt.amplitude  trial 2: value -0.005 failed: " + why +
                                     "; stepping back to -0.003, halfway to the best trial so far"});
  // The last failure, after which the solve stops: no step back.
  EXPECT_EQ(format_trial_lines({0, 12, {-0.0051}, {none}, none, why}, "burn1.tilt.amplitude"),
            std::vector<std::string>{"targets.1 burn1.tilt.amplitude  trial 12: value -0.0051 failed: " + why});
  // Newton's method: values, and why.
  EXPECT_EQ(format_trial_lines({0, 5, {-0.006, -0.007}, {none, none}, none, why}, "[a, b]"),
            std::vector<std::string>{"targets.1 [a, b]  trial 5: values [-0.006, -0.007] failed: " + why});
}

}  // namespace
}  // namespace ascent
