// The live progress of an optimisation. Reference: the brief's line ("optimising: iteration 12,
// 340 flights, final_mass 7480.2 kg, max violation 0.03"; the violation is over each constraint's
// tolerance, as OptimizationProgress defines it) and the convention of the other live output: on
// a terminal a line redrawn in place (carriage return, text, erase to the end of the line, as the
// sweep's progress line), elsewhere one line per iteration like the target log. Numbers are
// hand-picked; a temporary file stands in for stderr.
#include "cli/optimization_progress.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "optimization_fixture.h"
#include "output/iteration_log.h"

namespace ascent {
namespace {

using testing::optimal_result;
using testing::optimise_mission;

// What was written to `file` so far.
std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c; (c = std::fgetc(file)) != EOF;) text.push_back(static_cast<char>(c));
  return text;
}

TEST(OptimizationProgress, LineNamesIterationFlightsObjectiveAndViolation) {
  const MissionSettings mission = optimise_mission();
  EXPECT_EQ(format_optimization_progress({12, 340, 7480.2, 0.03}, *mission.optimize),
            "optimising: iteration 12, 340 flights, final_mass 7480.2 kg, max violation/tolerance 0.03");
  // A goal objective in the report's units (km for an altitude); no constraints, no violation.
  OptimizeSettings apogee = *mission.optimize;
  apogee.objective = {true, ObjectiveKind::goal, GoalKind::apogee_altitude, 1};
  apogee.constraints.clear();
  EXPECT_EQ(format_optimization_progress({3, 40, 250125.0, 0.0}, apogee),
            "optimising: iteration 3, 40 flights, apogee_altitude 250.125 km");
}

TEST(OptimizationProgress, NotATerminalLogsOneLinePerIteration) {
  const MissionSettings mission = optimise_mission();
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    OptimizationProgressLog log(*mission.optimize, file, false);
    log.report({1, 5, 7000.0, 2.5});
    log.report({2, 10, 7400.5, 0.5});
    log.finish(optimal_result());
  }
  EXPECT_EQ(contents(file),
            "optimising: iteration 1, 5 flights, final_mass 7000 kg, max violation/tolerance 2.5\n"
            "optimising: iteration 2, 10 flights, final_mass 7400.5 kg, max violation/tolerance 0.5\n"
            "optimisation: optimal, 12 iterations, 340 flights, 2.1 ms per flight\n");
  std::fclose(file);
}

TEST(OptimizationProgress, OnATerminalOneLineIsRedrawnAndEndedAtTheFinish) {
  const MissionSettings mission = optimise_mission();
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    OptimizationProgressLog log(*mission.optimize, file, true);
    log.report({1, 5, 7000.0, 2.5});  // drawn: the first draw is always due
    log.report({2, 10, 7400.5, 0.5});  // within 0.2 s: kept for the finish
    log.finish(optimal_result());
  }
  EXPECT_EQ(contents(file),
            "\roptimising: iteration 1, 5 flights, final_mass 7000 kg, max violation/tolerance 2.5\x1b[K"
            "\roptimising: iteration 2, 10 flights, final_mass 7400.5 kg, max violation/tolerance 0.5\x1b[K\n"
            "optimisation: optimal, 12 iterations, 340 flights, 2.1 ms per flight\n");
  std::fclose(file);
}

TEST(OptimizationProgress, InterruptedTheLastLineIsEndedNotErased) {
  const MissionSettings mission = optimise_mission();
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    OptimizationProgressLog log(*mission.optimize, file, true);
    log.report({1, 5, 7000.0, 2.5});
  }  // the solve unwound (Ctrl-C): no finish
  EXPECT_EQ(contents(file), "\roptimising: iteration 1, 5 flights, final_mass 7000 kg, max violation/tolerance 2.5\x1b[K\n");
  std::fclose(file);
}

TEST(OptimizationProgress, CostLineLeavesOutAnUnmeasuredTiming) {
  OptimizationResult result = optimal_result();
  result.seconds_per_flight = 0.0;
  result.iterations = 1;
  result.evaluations = 1;
  EXPECT_EQ(optimization_cost_line(result), "optimisation: optimal, 1 iteration, 1 flight");
}

}  // namespace
}  // namespace ascent
