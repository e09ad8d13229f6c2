#include "solve/newton_target.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "loader/si_units.h"
#include "solve/flight_failure.h"
#include "solve/newton.h"

namespace ascent {
namespace {

// Newton's method converges quadratically near a root; when the last kStallUpdates updates did
// not even halve the residuals (each in units of its goal tolerance, as the line search measures
// them), it is sliding along a minimum of the miss instead.
constexpr std::size_t kStallUpdates = 10;

double scaled_residual(const TargetSettings& target, const TargetIterate& iterate) {
  double sum = 0.0;
  for (std::size_t i = 0; i < iterate.residuals.size(); ++i) {
    const double r = iterate.residuals[i] / target.goals[i].tolerance;
    sum += r * r;
  }
  return std::sqrt(sum);
}

bool newton_stalled(const TargetSettings& target, const std::vector<TargetIterate>& iterations) {
  std::vector<const TargetIterate*> accepted;  // the failed trials say nothing about the residual
  for (const TargetIterate& it : iterations)
    if (!it.failure) accepted.push_back(&it);
  if (accepted.size() <= kStallUpdates) return false;
  const double before = scaled_residual(target, *accepted[accepted.size() - 1 - kStallUpdates]);
  const double after = scaled_residual(target, *accepted.back());
  return !(after < 0.5 * before);
}

// "flight_path_angle 1.2e-07 rad, altitude -3.5 m".
std::string residuals_text(const TargetSettings& target, const std::vector<double>& residuals) {
  std::string out;
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    out += fmt::format("{}{} {} {}", i ? ", " : "", goal_name(target.goals[i].kind), residuals[i],
                       si_unit(target.goals[i].kind));
  }
  return out;
}

}  // namespace

bool solve_newton_target(const MissionSettings& mission, std::size_t target_index, TargetTrials& trials,
                         const SolveObservers& observers, Summary& summary) {
  const TargetSettings& target = mission.targets[target_index];
  const std::size_t n = target.vary.size();
  const std::vector<double> no_residuals(n, std::numeric_limits<double>::quiet_NaN());
  TargetResult& result = summary.targets.emplace_back();
  result.several = true;
  for (const TargetVariable& v : target.vary) result.vary_paths.push_back(v.path);

  auto trial = [&](const std::vector<double>& values, std::vector<double>& residuals) {
    const TrialResult& flown = trials.fly(values);
    if (observers.on_trial) {
      observers.on_trial({target_index, trials.count(), values, flown.residuals,
                          std::numeric_limits<double>::quiet_NaN(), flown.failure_reason});
    }
    if (flown.flew()) residuals = flown.residuals;
    return flown.flew();
  };

  NewtonSettings settings;
  for (const TargetVariable& v : target.vary) {
    settings.start.push_back(v.start);
    settings.tolerance.push_back(v.tolerance);
  }
  for (const TargetGoal& g : target.goals) settings.goal_scale.push_back(g.tolerance);
  settings.max_iterations = target.max_iterations;
  const NewtonResult solved = newton_solve(settings, trial);
  for (const NewtonIterate& it : solved.iterations) {
    result.iterations.push_back(trials.iterate(it.trial, it.values, it.residuals.empty() ? no_residuals : it.residuals));
  }
  result.values = result.iterations.back().values;
  result.residuals = result.iterations.back().residuals;
  const std::string at = mission.stages[target.at_stage_index].id;

  switch (solved.status) {
    case NewtonStatus::converged: break;
    case NewtonStatus::trial_failed:
      if (const auto& flight = trials.last().failed_flight) {
        fail_flight(summary, mission, *flight,
                    fmt::format(" in trial {} of target {} ({})", trials.count(), target_index + 1,
                                values_text(target, result.values)));
      } else {
        summary.termination = Termination::parameter_out_of_range;
        summary.reason = trials.last().failure_reason;
      }
      return false;
    case NewtonStatus::singular_jacobian:
      summary.termination = Termination::singular_jacobian;
      summary.reason = fmt::format(
          "the Jacobian is singular at {}: the goals at the end of {} do not depend independently on these values "
          "(a value that moves no goal, or two that move them alike); residuals {}",
          values_text(target, result.values), at, residuals_text(target, result.residuals));
      return false;
    case NewtonStatus::max_iterations:
      if (newton_stalled(target, result.iterations)) {
        // Many updates that no longer reduce the residuals: a minimum of the miss that is not a
        // root, so the goals cannot all be met with these values (from here).
        summary.termination = Termination::goal_missed;
        summary.reason = fmt::format(
            "the goals look unreachable: in {} Newton updates the residuals stopped decreasing (the last {} "
            "reduced their scaled size by less than half), at {}; residuals {}",
            target.max_iterations, kStallUpdates, values_text(target, result.values),
            residuals_text(target, result.residuals));
        return false;
      }
      summary.termination = Termination::max_iterations;
      summary.reason = fmt::format("no convergence in {} Newton updates (last {}; residuals {})", target.max_iterations,
                                   values_text(target, result.values), residuals_text(target, result.residuals));
      return false;
    case NewtonStatus::goal_missed:
      // A small step from a Jacobian rebuilt by differences that did not halve the miss: stalled
      // where the residual is smallest, not at a root.
      summary.termination = Termination::goal_missed;
      summary.reason = fmt::format(
          "Newton's steps stalled at {}: a step below tolerance left the goals missing (residuals {}) and did not "
          "halve the miss, so the goals are out of reach with these values from here",
          values_text(target, result.values), residuals_text(target, result.residuals));
      return false;
  }
  result.converged = true;
  return true;
}

}  // namespace ascent
