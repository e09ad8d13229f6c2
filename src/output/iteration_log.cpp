#include "output/iteration_log.h"

#include <cmath>

#include <fmt/format.h>

#include "loader/si_units.h"
#include "output/optimization_units.h"

namespace ascent {
namespace {

// Newton's method: every flight, one line (the Jacobian's columns and the line search included).
std::string format_newton_trial_line(const TrialEvent& trial, const std::string& target) {
  std::string values, residuals;
  for (double v : trial.values) values += fmt::format("{}{:.10g}", values.empty() ? "" : ", ", v);
  for (double r : trial.residuals) residuals += fmt::format("{}{:.10g}", residuals.empty() ? "" : ", ", r);
  if (!trial.failure.empty()) {
    return fmt::format("{}  trial {}: values [{}] failed: {}", target, trial.index, values, trial.failure);
  }
  return fmt::format("{}  trial {}: values [{}], residuals [{}]", target, trial.index, values, residuals);
}

}  // namespace

std::vector<std::string> format_trial_lines(const TrialEvent& trial, const std::string& vary_path) {
  // targets.N counts from 1, as the paths of the mission file do.
  const std::string target = fmt::format("targets.{} {}", trial.target_index + 1, vary_path);
  if (trial.values.size() != 1) return {format_newton_trial_line(trial, target)};
  const double value = trial.values.front();
  const double residual = trial.residuals.front();
  const bool has_next = std::isfinite(trial.next_value);
  if (!trial.failure.empty()) {
    std::string line = fmt::format("{}  trial {}: value {:.10g} failed: {}", target, trial.index, value, trial.failure);
    if (has_next) line += fmt::format("; stepping back to {:.10g}, halfway to the best trial so far", trial.next_value);
    return {line};
  }
  std::vector<std::string> lines;
  // Ten significant digits, the listing's precision; summary.json keeps every digit.
  if (trial.index <= 2 || !has_next) {
    lines.push_back(fmt::format("{}  trial {}: value {:.10g}, residual {:.10g}", target, trial.index, value, residual));
  }
  if (has_next) {
    lines.push_back(fmt::format("{}  XN EQ. {:.10g}, YO EQ. {:.10g}", target, trial.next_value, residual));
  }
  return lines;
}

std::string format_optimization_progress(const OptimizationProgress& progress, const OptimizeSettings& optimize) {
  const std::string name = objective_name(optimize.objective);
  const ReportValue objective = in_report_units(objective_unit(name), progress.objective_value);
  std::string line = fmt::format("optimising: iteration {}, {} flights, {} {:.10g}{}{}", progress.iteration,
                                 progress.evaluations, name, objective.value, *objective.unit ? " " : "", objective.unit);
  // Over each constraint's tolerance, so that 1 is the edge of feasibility whatever the units.
  if (!optimize.constraints.empty()) line += fmt::format(", max violation/tolerance {:.3g}", progress.max_violation);
  return line;
}

std::string vary_label(const TargetSettings& target) {
  if (target.method == TargetMethod::secant) return target.vary.front().path;
  std::string paths;
  for (const TargetVariable& v : target.vary) paths += (paths.empty() ? "" : ", ") + v.path;
  return "[" + paths + "]";
}

}  // namespace ascent
