#include "solve/secant_target.h"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "loader/si_units.h"
#include "solve/flight_failure.h"
#include "solve/secant.h"

namespace ascent {
namespace {

// "v1: r1, v2: r2, ...", every trial of a failed target for its message; a long list keeps the two
// guesses and the last ten trials, which say where it went.
std::string iterates_text(const std::vector<Iterate>& iterations) {
  constexpr std::size_t kShown = 12;
  std::string text;
  for (std::size_t i = 0; i < iterations.size(); ++i) {
    if (iterations.size() > kShown && i >= 2 && i < iterations.size() - (kShown - 2)) {
      if (i == 2) text += ", ...";
      continue;
    }
    text += fmt::format("{}{}: {}", i == 0 ? "" : ", ", iterations[i].value, iterations[i].residual);
  }
  return text;
}

}  // namespace

bool solve_secant_target(const MissionSettings& mission, std::size_t target_index, TargetTrials& trials,
                         const SolveObservers& observers, Summary& summary) {
  const TargetSettings& target = mission.targets[target_index];
  const TargetVariable& variable = target.vary.front();
  const TargetGoal& goal = target.goals.front();
  TargetResult& result = summary.targets.emplace_back();
  result.vary_paths = {variable.path};

  std::vector<double> values(1);
  auto trial = [&](double value, double& residual) {
    values[0] = value;
    const TrialResult& flown = trials.fly(values);
    if (flown.flew()) residual = flown.residuals[0];
    return flown.flew();
  };
  // The secant shows each trial once, right after flying it and before flying the next: the trial
  // flown last is the one shown, and the count of trials flown is its index.
  auto on_trial = [&](double value, double residual, double next_value) {
    if (observers.on_trial) {
      observers.on_trial({target_index, trials.count(), {value}, {residual}, next_value, trials.last().failure_reason});
    }
  };

  SecantSettings secant{variable.start, target.second_guess, variable.tolerance, target.max_iterations};
  secant.goal_tolerance = goal.tolerance;
  const SecantResult solved = secant_solve(secant, trial, on_trial);
  for (std::size_t k = 0; k < solved.iterations.size(); ++k) {
    const Iterate& it = solved.iterations[k];
    result.iterations.push_back(trials.iterate(k + 1, {it.value}, {it.residual}));
  }
  const double value = solved.iterations.back().value;
  const double residual = solved.iterations.back().residual;
  result.values = {value};
  result.residuals = {residual};
  const std::string stepped_back =
      solved.step_backs == 0 ? "" : fmt::format(" (after {} steps back from failed trials)", solved.step_backs);

  switch (solved.status) {
    case SecantStatus::converged: break;
    case SecantStatus::trial_failed:
      if (const auto& flight = trials.last().failed_flight) {
        fail_flight(summary, mission, *flight,
                    fmt::format(" in trial {} of target {} ({} = {}){}", trials.count(), target_index + 1,
                                variable.path, value, stepped_back));
      } else {
        summary.termination = Termination::parameter_out_of_range;
        summary.reason = trials.last().failure_reason + stepped_back;
      }
      return false;
    case SecantStatus::equal_residuals:
      summary.termination = Termination::equal_residuals;
      summary.reason = fmt::format("the last two trials gave the same residual {} {}: the secant step is "
                                   "undefined (the goal does not depend on the value here)",
                                   residual, si_unit(goal.kind));
      return false;
    case SecantStatus::max_iterations:
      summary.termination = Termination::max_iterations;
      summary.reason = fmt::format("no convergence in {} secant updates (last value {}, residual {} {})",
                                   target.max_iterations, value, residual, si_unit(goal.kind));
      return false;
    case SecantStatus::runaway_step:
      summary.termination = Termination::runaway_step;
      summary.reason = fmt::format(
          "the secant step ran away: from {} the next iterate would be {}, farther than {} (100 times the guesses' "
          "scale), so the goal hardly depends on the value there; iterates (value: residual {}): {}",
          value, solved.runaway_next, secant_step_bound(secant), si_unit(goal.kind),
          iterates_text(solved.iterations));
      return false;
    case SecantStatus::goal_missed: {
      // A small step that did not halve the miss: the goal is out of reach near here.
      const double before = solved.iterations[solved.iterations.size() - 2].residual;
      summary.termination = Termination::goal_missed;
      summary.reason = fmt::format(
          "the secant step stalled at {}: a step below tolerance ({}) left the goal missing by {} {} (goal_tolerance "
          "{} {}; the trial before missed by {} {}), so the goal is out of reach here",
          value, variable.tolerance, residual, si_unit(goal.kind), goal.tolerance, si_unit(goal.kind), before,
          si_unit(goal.kind));
      return false;
    }
  }
  result.converged = true;
  return true;
}

}  // namespace ascent
