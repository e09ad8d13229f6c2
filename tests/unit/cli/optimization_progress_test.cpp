// The live progress of an optimisation. Reference: the brief's line ("optimising: iteration 12,
// 340 flights, final_mass 7480.2 kg, max violation 0.03"; the violation is over each constraint's
// tolerance, as OptimizationProgress defines it) and the convention of the other live output: on
// a terminal a line redrawn in place (carriage return, text, erase to the end of the line, as the
// sweep's progress line), at most once per 0.2 s, elsewhere one line per iteration like the target
// log. Numbers are hand-picked; a temporary file stands in for stderr, a test clock for time.
#include "cli/optimization_progress.h"

#include <chrono>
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

// The test's clock: the rate limit (at most one draw per 0.2 s, cli/live_line.h) is timed by it,
// never by the wall clock, so a loaded machine cannot change what is drawn.
LiveLine::Clock::time_point fake_now;
LiveLine::Clock::time_point fake_clock() { return fake_now; }
void advance_ms(int ms) { fake_now += std::chrono::milliseconds(ms); }

TEST(OptimizationProgress, OnATerminalOneLineIsRedrawnAndEndedAtTheFinish) {
  const MissionSettings mission = optimise_mission();
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    OptimizationProgressLog log(*mission.optimize, file, true, &fake_clock);
    log.report({1, 5, 7000.0, 2.5});  // drawn: the first draw is always due
    advance_ms(100);
    log.report({2, 10, 7400.5, 0.5});  // 0.1 s after the last draw: skipped
    advance_ms(99);
    log.report({3, 15, 7450.0, 0.25});  // 0.199 s: skipped, kept for later
    advance_ms(1);
    log.report({4, 20, 7470.0, 0.125});  // 0.2 s: drawn
    advance_ms(50);
    log.report({5, 25, 7480.0, 0.0625});  // 0.05 s: kept for the finish
    log.finish(optimal_result());
  }
  EXPECT_EQ(contents(file),
            "\roptimising: iteration 1, 5 flights, final_mass 7000 kg, max violation/tolerance 2.5\x1b[K"
            "\roptimising: iteration 4, 20 flights, final_mass 7470 kg, max violation/tolerance 0.125\x1b[K"
            "\roptimising: iteration 5, 25 flights, final_mass 7480 kg, max violation/tolerance 0.0625\x1b[K\n"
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
