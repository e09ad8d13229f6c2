// A progress line on stderr for long runs: done/total, rate and time left, redrawn in place at
// most a few times a second (cli/live_line.h). Only when stderr is a terminal: a log file or a
// pipe gets nothing.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "cli/live_line.h"

namespace ascent {

class ProgressLine {
 public:
  // `noun` names what is counted ("cases"). Enabled only when stderr is a terminal.
  ProgressLine(std::uint64_t total, std::string noun);

  bool enabled() const { return line_.enabled(); }
  // Redraws the line, unless it was drawn less than 0.2 s ago (or `force`).
  void update(std::uint64_t done, bool force = false);
  // Erases the line, so that other output to the same terminal starts on a clean line.
  void clear() { line_.clear(); }
  // Draws the final count and ends the line.
  void finish(std::uint64_t done);

 private:
  using Clock = std::chrono::steady_clock;
  std::uint64_t total_;
  std::string noun_;
  LiveLine line_;
  Clock::time_point start_ = Clock::now();
};

// "1:02:03", "2:03": a duration in whole seconds for people.
std::string clock_text(double seconds);

}  // namespace ascent
