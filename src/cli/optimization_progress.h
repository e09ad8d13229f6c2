// The live progress of `ascent solve` on an optimise mission, on stderr beside the target log.
// On a terminal one line redrawn in place after each iteration (at most five times a second);
// otherwise, as the target log does for every trial, one line per iteration, so a log file keeps
// the history:
//   optimising: iteration 12, 340 flights, final_mass 7480.2 kg, max violation/tolerance 0.03
// After the solve, a closing line says what it cost (stderr only: timings are not data):
//   optimisation: optimal, 14 iterations, 402 flights, 2.31 ms per flight
#pragma once

#include <cstdio>
#include <string>

#include "cli/live_line.h"
#include "settings/mission_settings.h"
#include "solve/summary.h"

namespace ascent {

class OptimizationProgressLog {
 public:
  // On stderr, redrawn in place when stderr is a terminal.
  explicit OptimizationProgressLog(const OptimizeSettings& optimize);
  // On `stream`, as a terminal or not, the rate limit timed by `now` (tests).
  OptimizationProgressLog(const OptimizeSettings& optimize, std::FILE* stream, bool terminal,
                          LiveLine::Now now = &LiveLine::Clock::now);
  // Interrupted, the last iteration stays on screen above the message that follows.
  ~OptimizationProgressLog() { line_.end_line(); }

  void report(const OptimizationProgress& progress);
  // Ends the live line (its last iteration kept on screen) and prints the closing line.
  void finish(const OptimizationResult& result);

 private:
  const OptimizeSettings& optimize_;
  std::FILE* stream_;
  LiveLine line_;
  std::string latest_;  // the last iteration's line, drawn at the end should the rate limit have skipped it
};

// The closing line, without its newline.
std::string optimization_cost_line(const OptimizationResult& result);

}  // namespace ascent
