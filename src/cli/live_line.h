// One line of stderr redrawn in place (carriage return, erase to the end of the line), for the
// progress of long runs on a terminal. Disabled when the stream is not a terminal: a log file or
// a pipe gets none of it (the commands log lines there instead, or nothing).
#pragma once

#include <chrono>
#include <cstdio>
#include <string_view>

namespace ascent {

class LiveLine {
 public:
  using Clock = std::chrono::steady_clock;
  // Where the time of a draw comes from: the steady clock, or a test's own (so a test of the rate
  // limit never depends on how fast the machine runs it).
  using Now = Clock::time_point (*)();

  // On stderr, enabled when stderr is a terminal.
  LiveLine();
  // On `stream`, enabled as given (tests draw into a file).
  LiveLine(std::FILE* stream, bool enabled, Now now = &Clock::now);
  ~LiveLine();  // clears the line
  LiveLine(const LiveLine&) = delete;
  LiveLine& operator=(const LiveLine&) = delete;

  bool enabled() const { return enabled_; }
  // Whether a redraw is due: never drawn, or last drawn 0.2 s ago or more, so a fast loop does not
  // flood the terminal.
  bool due() const;
  // Redraws the line as `text` (no newline in it), now.
  void draw(std::string_view text);
  // Erases the line, so that other output to the same terminal starts on a clean line.
  void clear();
  // Ends the line where it stands, its last text kept on screen.
  void end_line();

 private:
  std::FILE* stream_;
  bool enabled_;
  Now now_;
  bool drawn_ = false;
  Clock::time_point last_draw_{};
};

}  // namespace ascent
