#include "output/failure_message.h"

#include <fmt/format.h>

#include "output/optimization_units.h"

namespace ascent {
namespace {

// The optimiser's sentence; without one, what the result shows: the worst constraint of the least
// infeasible point, or the status the optimiser stopped with.
std::string optimization_reason(const Summary& summary) {
  if (!summary.reason.empty()) return summary.reason;
  const OptimizationResult& result = *summary.optimization;
  const OptimizationConstraint* worst = nullptr;
  for (const OptimizationConstraint& c : result.constraints) {
    if (!c.met() && (!worst || c.violation / c.tolerance > worst->violation / worst->tolerance)) worst = &c;
  }
  if (summary.termination == Termination::infeasible && worst) {
    // In the text report's units, so the line reads like its constraint table.
    const char* unit = constraint_unit(worst->goal);
    return fmt::format("no point meets every constraint; the least infeasible misses {}{} by {} (tolerance {})",
                       worst->goal, worst->at.empty() ? "" : " at " + worst->at, report_text(worst->violation, unit),
                       report_text(worst->tolerance, unit));
  }
  return fmt::format("{} (optimiser status {})", termination_name(summary.termination), result.status);
}

}  // namespace

bool is_flight_failure(Termination termination) {
  switch (termination) {
    case Termination::ground_impact:
    case Termination::no_lift_off:
    case Termination::mass_exhausted:
    case Termination::non_finite_state:
    case Termination::integration_failed: return true;
    default: return false;
  }
}

std::string failure_message(const Summary& summary) {
  if (summary.ok()) return {};
  return fmt::format("{}: {}", summary.mission, failure_description(summary));
}

std::string failure_description(const Summary& summary) {
  if (summary.ok()) return {};
  const std::string reason = summary.reason.empty() ? termination_name(summary.termination) : summary.reason;
  if (is_flight_failure(summary.termination)) {
    std::string where;
    if (summary.failed_stage) where += fmt::format(" in stage {}", *summary.failed_stage);
    // Six significant digits: enough to find the step, short enough to read.
    if (summary.failed_time_s) where += fmt::format(" at t = {:.6g} s", *summary.failed_time_s);
    return fmt::format("flight failed{}: {}", where, reason);
  }
  // An optimisation's own failures (a flight of its final point that failed is a flight failure).
  if (summary.optimization) return "optimisation failed: " + optimization_reason(summary);
  // A target's solve failed: the first target that did not converge is the one that stopped it.
  for (std::size_t i = 0; i < summary.targets.size(); ++i) {
    if (!summary.targets[i].converged) {
      return fmt::format("target {} ({}) failed: {}", i + 1, vary_text(summary.targets[i]), reason);
    }
  }
  return fmt::format("solve failed: {}", reason);
}

}  // namespace ascent
