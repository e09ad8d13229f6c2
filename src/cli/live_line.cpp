#include "cli/live_line.h"

#include <unistd.h>

namespace ascent {

LiveLine::LiveLine() : LiveLine(stderr, isatty(STDERR_FILENO) == 1) {}

LiveLine::LiveLine(std::FILE* stream, bool enabled, Now now) : stream_(stream), enabled_(enabled), now_(now) {}

LiveLine::~LiveLine() { clear(); }

bool LiveLine::due() const { return !drawn_ || now_() - last_draw_ >= std::chrono::milliseconds(200); }

void LiveLine::draw(std::string_view text) {
  if (!enabled_) return;
  last_draw_ = now_();
  std::fputc('\r', stream_);
  std::fwrite(text.data(), 1, text.size(), stream_);
  std::fputs("\x1b[K", stream_);
  std::fflush(stream_);
  drawn_ = true;
}

void LiveLine::clear() {
  if (!enabled_ || !drawn_) return;
  std::fputs("\r\x1b[K", stream_);
  std::fflush(stream_);
  drawn_ = false;
}

void LiveLine::end_line() {
  if (!enabled_ || !drawn_) return;
  std::fputc('\n', stream_);
  std::fflush(stream_);
  drawn_ = false;
}

}  // namespace ascent
