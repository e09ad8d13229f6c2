#include "cli/progress_line.h"

#include <cmath>

#include <fmt/format.h>

namespace ascent {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

ProgressLine::ProgressLine(std::uint64_t total, std::string noun) : total_(total), noun_(std::move(noun)) {}

void ProgressLine::update(std::uint64_t done, bool force) {
  if (!line_.enabled() || (!force && !line_.due())) return;
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double left_s = rate > 0.0 ? static_cast<double>(total_ - done) / rate : NAN;
  line_.draw(fmt::format("sweep: {}/{} {} ({:.1f}%), {:.4g} {}/s, ETA {}", done, total_, noun_,
                         total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0, rate,
                         noun_, clock_text(left_s)));
}

void ProgressLine::finish(std::uint64_t done) {
  if (!line_.enabled()) return;
  update(done, true);
  line_.end_line();
}

}  // namespace ascent
