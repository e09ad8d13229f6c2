#include "cli/optimization_progress.h"

#include <unistd.h>

#include <fmt/format.h>

#include "output/iteration_log.h"

namespace ascent {

OptimizationProgressLog::OptimizationProgressLog(const OptimizeSettings& optimize)
    : OptimizationProgressLog(optimize, stderr, isatty(STDERR_FILENO) == 1) {}

OptimizationProgressLog::OptimizationProgressLog(const OptimizeSettings& optimize, std::FILE* stream, bool terminal,
                                                 LiveLine::Now now)
    : optimize_(optimize), stream_(stream), line_(stream, terminal, now) {}

void OptimizationProgressLog::report(const OptimizationProgress& progress) {
  latest_ = format_optimization_progress(progress, optimize_);
  if (!line_.enabled()) {
    fmt::print(stream_, "{}\n", latest_);
  } else if (line_.due()) {
    line_.draw(latest_);
    latest_.clear();
  }
}

void OptimizationProgressLog::finish(const OptimizationResult& result) {
  if (line_.enabled()) {
    if (!latest_.empty()) line_.draw(latest_);
    line_.end_line();
  }
  fmt::print(stream_, "{}\n", optimization_cost_line(result));
}

std::string optimization_cost_line(const OptimizationResult& result) {
  std::string line = fmt::format("optimisation: {}, {} iteration{}, {} flight{}", result.status, result.iterations,
                                 result.iterations == 1 ? "" : "s", result.evaluations, result.evaluations == 1 ? "" : "s");
  if (result.seconds_per_flight > 0.0) line += fmt::format(", {:.3g} ms per flight", 1000.0 * result.seconds_per_flight);
  return line;
}

}  // namespace ascent
