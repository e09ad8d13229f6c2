#include "solve/solve_mission.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "analysis/angle_of_attack_watch.h"
#include "flight/flight_plan.h"
#include "flight/fly.h"
#include "physics/forces.h"
#include "physics/loss_budget.h"
#include "physics/state.h"
#include "settings/si_units.h"
#include "settings/staging_mass.h"
#include "solve/launch_site_injections.h"
#include "solve/newton.h"
#include "solve/payload_capability.h"
#include "solve/secant.h"
#include "solve/stage_parameter.h"
#include "solve/trial_flights.h"
#include "vehicle/derive_stages.h"

namespace ascent {
namespace {

double goal_quantity(GoalKind goal, const State& state) {
  switch (goal) {
    case GoalKind::flight_path_angle: return state.flight_path_angle_rad;
    case GoalKind::altitude: return state.altitude_m;
    case GoalKind::speed: return state.speed_m_s;
    case GoalKind::range: return state.range_m;
  }
  return std::nan("");
}

const char* failure_words(Termination termination) {
  switch (termination) {
    case Termination::ground_impact: return "ground impact";
    case Termination::no_lift_off: return "no lift-off: the thrust does not exceed the weight at launch";
    case Termination::mass_exhausted: return "mass exhausted";
    case Termination::non_finite_state: return "the state became non-finite";
    case Termination::integration_failed:
      return "the adaptive integrator could not meet its tolerance (the step size fell to rounding)";
    default: return termination_name(termination);
  }
}

constexpr double kStandardGravity_m_s2 = 9.80665;

TrajectoryRow trajectory_row(const FlightPlan& plan, std::size_t i, double stage_time_s, const StateRecord& point,
                             const BudgetedState& x) {
  const ForceSample f = evaluate_forces(plan.stages[i].model, plan.environment, stage_time_s, x.state);
  TrajectoryRow row;
  row.stage_index = i;
  row.state = point;
  row.alpha_rad = f.alpha_rad;
  row.thrust_n = f.thrust_n;
  row.drag_n = f.drag_n;
  row.lift_n = f.lift_per_sin_alpha_n * std::sin(f.alpha_rad);
  row.mach = f.mach;
  row.dynamic_pressure_pa = f.dynamic_pressure_pa;
  row.ideal_delta_v_m_s = x.losses.ideal_m_s;
  row.gravity_loss_m_s = x.losses.gravity_m_s;
  row.drag_loss_m_s = x.losses.drag_m_s;
  row.steering_loss_m_s = x.losses.steering_m_s;
  row.back_pressure_loss_m_s = x.losses.back_pressure_m_s;
  // The sensed acceleration: thrust along the axis (at alpha to the flight path), drag against
  // the flight path, lift across it; gravity excluded.
  const double along = row.thrust_n * std::cos(row.alpha_rad) - row.drag_n;
  const double across = row.thrust_n * std::sin(row.alpha_rad) + row.lift_n;
  row.acceleration_g = std::hypot(along, across) / point.mass_kg / kStandardGravity_m_s2;
  return row;
}

void track_peak(Peak& peak, double value, double time_s, const std::string& stage) {
  if (peak.stage.empty() || value > peak.value) peak = {value, time_s, stage};
}

void track_events(FlightEvents& events, const TrajectoryRow& row, const std::string& stage) {
  track_peak(events.max_dynamic_pressure_pa, row.dynamic_pressure_pa, row.state.time_s, stage);
  track_peak(events.max_acceleration_g, row.acceleration_g, row.state.time_s, stage);
  track_peak(events.max_q_alpha_pa_rad, row.dynamic_pressure_pa * std::fabs(row.alpha_rad), row.state.time_s, stage);
}

// The rocket equation per burn, from the vacuum exhaust speed v_e = T_vac / mdot. Every stage with
// thrust is a burn, as it is for the integral of T_vac / M beside it: a stage the sum skipped
// would open a gap between the two that no step size closes. Without mass flow (which the loader
// and the trials reject) the ideal is the equation's limit T_vac t / m0, what the integral gives.
LossBudget loss_budget(const std::vector<StageSettings>& stages, const LossIntegrals& losses) {
  LossBudget budget;
  for (const StageSettings& stage : stages) {
    if (!(stage.vacuum_thrust_n > 0.0)) continue;
    const double ideal =
        stage.mass_flow_kg_s > 0.0
            ? stage.vacuum_thrust_n / stage.mass_flow_kg_s * std::log(stage.initial_mass_kg / stage_end_mass_kg(stage))
            : stage.vacuum_thrust_n * stage.duration_s / stage.initial_mass_kg;
    budget.burns.push_back({stage.id, ideal});
    budget.ideal_delta_v_m_s += ideal;
  }
  budget.gravity_loss_m_s = losses.gravity_m_s;
  budget.drag_loss_m_s = losses.drag_m_s;
  budget.steering_loss_m_s = losses.steering_m_s;
  budget.back_pressure_loss_m_s = losses.back_pressure_m_s;
  budget.integrated_ideal_m_s = losses.ideal_m_s;
  return budget;
}

// "ground impact (altitude -1.97 km, speed 1.84 km/s)": what stopped a flight, and the state there.
std::string what_happened(const FlightOutcome& outcome) {
  return fmt::format("{} (altitude {:.6g} km, speed {:.6g} km/s)", failure_words(outcome.termination),
                     outcome.state.altitude_m / 1000.0, outcome.state.speed_m_s / 1000.0);
}

// Marks the summary failed by a flight that stopped early. The stage and the time go into their
// own fields (the messages put them first); the reason says what happened and, in `context`,
// which flight it was.
void fail_flight(Summary& summary, const MissionSettings& mission, const FlightOutcome& outcome,
                 const std::string& context) {
  summary.termination = outcome.termination;
  summary.failed_stage = mission.stages[outcome.stage_index].id;
  summary.failed_time_s = outcome.time_s;
  summary.reason = what_happened(outcome) + context;
}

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

// Where a target's trials start: the report's STORE, the state at the start of the first stage
// its variable affects, flown with every earlier target's converged value in place.
struct StoredState {
  std::size_t stage_index = 0;
  State state = launch_state();
};

// In the vehicle form a stage's duration decides the propellant it leaves, hence the masses of
// every later stage of motion: when a target varies a duration, the stages are derived again
// from the vehicle (the loader lets a target vary no other value the vehicle sets). Empty, or
// why the stages cannot be derived (a burn longer than its propellant lasts).
std::string derive_again_for_durations(const MissionSettings& mission, const TargetSettings& target,
                                       std::vector<StageSettings>& stages) {
  if (!mission.vehicle) return "";
  bool duration = false;
  for (const TargetVariable& v : target.vary) duration = duration || v.parameter.field == StageField::duration;
  if (!duration) return "";
  try {
    derive_stages(with_motion_durations(*mission.vehicle, stages), stages);
  } catch (const std::invalid_argument& problem) {
    return problem.what();
  }
  return "";
}

// "flight failed in stage coast1 at t = 560 s: ground impact (altitude -1.97 km, speed 1.84 km/s)":
// one failed trial, as its iterate in summary.json and its line in the live log say it.
// The stage and time come first, as failure_description() puts them for a failed solve.
std::string trial_failure_text(const MissionSettings& mission, const FlightOutcome& outcome) {
  return fmt::format("flight failed in stage {} at t = {:.6g} s: {}", mission.stages[outcome.stage_index].id,
                     outcome.time_s, what_happened(outcome));
}

// Solves one target by the secant method; on success writes the converged value into `stages`.
bool solve_target(const MissionSettings& mission, std::size_t target_index, const StoredState& stored,
                  std::vector<StageSettings>& stages, TrialFlights& flights, const SolveObservers& observers,
                  Summary& summary) {
  const TargetSettings& target = mission.targets[target_index];
  const TargetVariable& variable = target.vary.front();
  const TargetGoal& goal = target.goals.front();
  TargetResult& result = summary.targets.emplace_back();
  result.vary_paths = {variable.path};

  std::vector<StageSettings> trial_stages = stages;
  std::optional<FlightOutcome> failed_flight;
  std::string out_of_range;
  // One per trial flown, in the order of the secant's iterations: why it failed, if it did.
  std::vector<std::pair<std::optional<Termination>, std::string>> failures;
  auto trial = [&](double value, double& residual) {
    StageSettings& varied = trial_stages[variable.parameter.stage_index];
    set_stage_parameter(varied, variable.parameter.field, value);
    out_of_range = stage_out_of_range(varied);
    if (out_of_range.empty()) out_of_range = derive_again_for_durations(mission, target, trial_stages);
    if (out_of_range.empty()) out_of_range = staging_out_of_range(trial_stages);
    if (!out_of_range.empty()) {
      failed_flight.reset();
      failures.emplace_back(Termination::parameter_out_of_range,
                            fmt::format("trial value {} is out of range: {}", value, out_of_range));
      return false;
    }
    const FlightOutcome outcome = flights.fly(trial_stages, stored.stage_index, target.at_stage_index, stored.state);
    if (outcome.termination != Termination::ok) {
      failed_flight = outcome;
      failures.emplace_back(outcome.termination, trial_failure_text(mission, outcome));
      return false;
    }
    failures.emplace_back();
    residual = goal_quantity(goal.kind, outcome.state) - goal.value;
    return true;
  };
  std::size_t trial_count = 0;
  // The secant shows each trial right after flying it: the failure recorded last is its own.
  auto on_trial = [&](double value, double residual, double next_value) {
    if (observers.on_trial) {
      observers.on_trial({target_index, ++trial_count, {value}, {residual}, next_value, failures.back().second});
    }
  };

  SecantSettings secant{variable.start, target.second_guess, variable.tolerance, target.max_iterations};
  secant.goal_tolerance = goal.tolerance;
  const SecantResult solved = secant_solve(secant, trial, on_trial);
  for (std::size_t k = 0; k < solved.iterations.size(); ++k) {
    const Iterate& it = solved.iterations[k];
    result.iterations.push_back({{it.value}, {it.residual}, failures[k].first, failures[k].second});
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
      if (failed_flight) {
        fail_flight(summary, mission, *failed_flight,
                    fmt::format(" in trial {} of target {} ({} = {}){}", trial_count, target_index + 1, variable.path,
                                value, stepped_back));
      } else {
        summary.termination = Termination::parameter_out_of_range;
        summary.reason = failures.back().second + stepped_back;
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
  set_stage_parameter(stages[variable.parameter.stage_index], variable.parameter.field, value);
  derive_again_for_durations(mission, target, stages);  // flown as a trial already: derivable
  return true;
}

// "burn1.tilt.amplitude = -0.006 rad/s, burn2.tilt.amplitude = -0.007 rad/s".
std::string values_text(const TargetSettings& target, const std::vector<double>& values) {
  std::string out;
  for (std::size_t j = 0; j < values.size(); ++j) {
    const char* unit = si_unit(target.vary[j].parameter.field);
    out += fmt::format("{}{} = {}{}{}", j ? ", " : "", target.vary[j].path, values[j], *unit ? " " : "", unit);
  }
  return out;
}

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

// Solves one target that varies a list by Newton's method (solve/newton.h), from `start`, for as
// many goals; every trial flight (the Jacobian's columns and the line search's candidates too)
// goes to the live log, the summary keeps the accepted iterates. On success writes the converged
// values into `stages`.
bool solve_newton_target(const MissionSettings& mission, std::size_t target_index, const StoredState& stored,
                         std::vector<StageSettings>& stages, TrialFlights& flights, const SolveObservers& observers,
                         Summary& summary) {
  const TargetSettings& target = mission.targets[target_index];
  const std::size_t n = target.vary.size();
  const std::vector<double> no_residuals(n, std::numeric_limits<double>::quiet_NaN());
  TargetResult& result = summary.targets.emplace_back();
  result.several = true;
  for (const TargetVariable& v : target.vary) result.vary_paths.push_back(v.path);

  std::vector<StageSettings> trial_stages = stages;
  std::optional<FlightOutcome> failed_flight;
  std::string out_of_range;
  std::size_t trial_count = 0;
  // One per trial flown, in order (NewtonIterate::trial counts from 1): why it failed, if it did.
  std::vector<std::pair<std::optional<Termination>, std::string>> failures;
  auto report = [&](const std::vector<double>& values, const std::vector<double>& residuals,
                    std::optional<Termination> failure = std::nullopt, std::string why = "") {
    failures.emplace_back(failure, why);
    if (observers.on_trial) {
      observers.on_trial(
          {target_index, ++trial_count, values, residuals, std::numeric_limits<double>::quiet_NaN(), why});
    } else {
      ++trial_count;
    }
  };
  auto trial = [&](const std::vector<double>& values, std::vector<double>& residuals) {
    // Only the last trial's failure explains a stop: the line search may recover from a failed
    // candidate, and a later stop (a Jacobian column out of range) must not report that one.
    failed_flight.reset();
    out_of_range.clear();
    for (std::size_t j = 0; j < n; ++j) {
      set_stage_parameter(trial_stages[target.vary[j].parameter.stage_index], target.vary[j].parameter.field, values[j]);
    }
    for (std::size_t j = 0; j < n; ++j) {
      const std::string problem = stage_out_of_range(trial_stages[target.vary[j].parameter.stage_index]);
      if (!problem.empty()) {
        out_of_range = fmt::format("trial values ({}) are out of range: {}", values_text(target, values), problem);
        report(values, no_residuals, Termination::parameter_out_of_range, out_of_range);
        return false;
      }
    }
    for (const std::string& problem : {derive_again_for_durations(mission, target, trial_stages),
                                       staging_out_of_range(trial_stages)}) {
      if (problem.empty()) continue;
      out_of_range = fmt::format("trial values ({}) are out of range: {}", values_text(target, values), problem);
      report(values, no_residuals, Termination::parameter_out_of_range, out_of_range);
      return false;
    }
    const FlightOutcome outcome = flights.fly(trial_stages, stored.stage_index, target.at_stage_index, stored.state);
    if (outcome.termination != Termination::ok) {
      failed_flight = outcome;
      report(values, no_residuals, outcome.termination, trial_failure_text(mission, outcome));
      return false;
    }
    for (std::size_t i = 0; i < n; ++i) {
      residuals[i] = goal_quantity(target.goals[i].kind, outcome.state) - target.goals[i].value;
    }
    report(values, residuals);
    return true;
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
    const auto& failure = failures[it.trial - 1];
    result.iterations.push_back(
        {it.values, it.residuals.empty() ? no_residuals : it.residuals, failure.first, failure.second});
  }
  result.values = result.iterations.back().values;
  result.residuals = result.iterations.back().residuals;
  const std::string at = mission.stages[target.at_stage_index].id;

  switch (solved.status) {
    case NewtonStatus::converged: break;
    case NewtonStatus::trial_failed:
      if (failed_flight) {
        fail_flight(summary, mission, *failed_flight,
                    fmt::format(" in trial {} of target {} ({})", trial_count, target_index + 1,
                                values_text(target, result.values)));
      } else {
        summary.termination = Termination::parameter_out_of_range;
        summary.reason = out_of_range;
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
  for (std::size_t j = 0; j < n; ++j) {
    set_stage_parameter(stages[target.vary[j].parameter.stage_index], target.vary[j].parameter.field, result.values[j]);
  }
  derive_again_for_durations(mission, target, stages);  // flown as a trial already: derivable
  return true;
}


// The final flight without details: the bare state, flown to the same numbers, each stage's end
// recorded; or the last trial's, when that was this very flight (solve/trial_flights.h).
void fly_final_states(const MissionSettings& mission, const std::vector<StageSettings>& stages, TrialFlights& flights,
                      Summary& summary) {
  if (const std::vector<StateRecord>* flown = flights.stage_ends_from_launch(stages)) {
    for (std::size_t i = 0; i < stages.size(); ++i) summary.stages.push_back({stages[i].id, (*flown)[i]});
    summary.final = flown->back();
    return;
  }
  const FlightPlan plan = make_flight_plan(mission, stages);
  std::vector<StateRecord> stage_ends(stages.size());
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const State& x) {
    stage_ends[i] = state_record(plan, i, stage_time_s, time_s, x);
  };
  const FlightOutcome outcome = fly_stages(plan, 0, stages.size() - 1, launch_state(), observe);
  if (outcome.termination != Termination::ok) {
    fail_flight(summary, mission, outcome, "");
    return;
  }
  for (std::size_t i = 0; i < stages.size(); ++i) summary.stages.push_back({stages[i].id, stage_ends[i]});
  summary.final = stage_ends.back();
}

}  // namespace

Summary solve_mission(const MissionSettings& mission, const SolveObservers& observers) {
  // The payload capability solves this whole pipeline once per payload (without the block).
  if (mission.capability) return solve_payload_capability(mission, observers);
  Summary summary;
  summary.mission = mission.name;
  std::vector<StageSettings> stages = mission.stages;

  StoredState stored;
  TrialFlights flights(mission, stages);
  for (std::size_t k = 0; k < mission.targets.size(); ++k) {
    const TargetSettings& target = mission.targets[k];
    std::size_t first = target.vary.front().parameter.stage_index;  // the first stage its values affect
    for (const TargetVariable& v : target.vary) first = std::min(first, v.parameter.stage_index);
    if (first > stored.stage_index) {
      const FlightOutcome outcome = flights.fly(stages, stored.stage_index, first - 1, stored.state);
      if (outcome.termination != Termination::ok) {
        fail_flight(summary, mission, outcome, fmt::format(", flying to where target {} starts", k + 1));
        return summary;
      }
      stored = {first, outcome.state};
    }
    const bool solved = target.method == TargetMethod::secant
                            ? solve_target(mission, k, stored, stages, flights, observers, summary)
                            : solve_newton_target(mission, k, stored, stages, flights, observers, summary);
    if (!solved) return summary;
  }

  // The final flight, from launch, with every converged value in place.
  if (!observers.final_flight_details) {
    fly_final_states(mission, stages, flights, summary);
    summary.injections = launch_site_injections(mission, summary);
    return summary;
  }
  const FlightPlan plan = make_flight_plan(mission, stages);
  const std::size_t last = stages.size() - 1;
  std::vector<StateRecord> stage_ends(stages.size());
  FlightEvents events;
  AngleOfAttackWatch fit_range;
  auto observe = [&](std::size_t i, double stage_time_s, double time_s, const BudgetedState& x) {
    const StateRecord point = state_record(plan, i, stage_time_s, time_s, x.state);
    stage_ends[i] = point;
    const TrajectoryRow row = trajectory_row(plan, i, stage_time_s, point, x);
    track_events(events, row, mission.stages[i].id);
    fit_range.observe(mission.stages[i].id, time_s, row.alpha_rad, row.dynamic_pressure_pa,
                      row.drag_n != 0.0 || row.lift_n != 0.0);
    if (observers.on_trajectory) observers.on_trajectory(row);
  };
  BudgetedState end;
  const FlightOutcome outcome = fly_stages(plan, 0, last, BudgetedState{launch_state(), {}}, observe, &end);
  summary.angle_of_attack_warnings = fit_range.warnings();
  if (outcome.termination != Termination::ok) {
    fail_flight(summary, mission, outcome, "");
    return summary;
  }
  for (std::size_t i = 0; i <= last; ++i) summary.stages.push_back({stages[i].id, stage_ends[i]});
  summary.final = stage_ends[last];
  summary.budget = loss_budget(stages, end.losses);
  summary.events = events;
  summary.injections = launch_site_injections(mission, summary);
  return summary;
}

}  // namespace ascent
