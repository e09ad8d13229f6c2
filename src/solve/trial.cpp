#include "solve/trial.h"

#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "base/circle.h"
#include "loader/field_table.h"
#include "loader/si_units.h"
#include "solve/flight_failure.h"
#include "solve/goal_point.h"
#include "vehicle/derive_stages.h"

namespace ascent {
namespace {

// "trial value 122 is out of range: ..." for the secant method's one value; "trial values
// (burn1.duration = 122 s) are out of range: ..." for a list.
std::string out_of_range_text(const TargetSettings& target, const std::vector<double>& values,
                              const std::string& problem) {
  if (target.method == TargetMethod::secant) {
    return fmt::format("trial value {} is out of range: {}", values.front(), problem);
  }
  return fmt::format("trial values ({}) are out of range: {}", values_text(target, values), problem);
}

}  // namespace

double goal_residual(GoalKind kind, double got, double value) {
  const double residual = got - value;
  if (!loader::goal_spec(kind).circular) return residual;
  // An angle on a circle (raan, argument of perigee, longitude, heading), to (-pi, pi]: 359 deg
  // against a goal of 1 deg misses by -2 deg, not 358.
  return circle_difference_rad(residual);
}

TargetTrials::TargetTrials(const MissionSettings& mission, std::size_t target_index,
                           const std::vector<StageSettings>& stages, const StoredState& stored, TrialFlights& flights)
    : mission_(mission), target_(mission.targets[target_index]), stored_(stored), flights_(flights), stages_(stages) {
  if (mission.vehicle) {
    // The vehicle's plan as the mission writes it, with the durations the earlier targets
    // converged on: a burn without a duration still burns all the propellant left, so a trial
    // that shortens an earlier burn of the same vehicle stage lengthens it. This is the rule a
    // sweep case and a mission loaded with --set follow; freezing every derived duration (as
    // the trials did) left that propellant unburnt in the trial only
    // (issue 23, item 11: Regression.SplitBurnTrialFollowsThePlan).
    vehicle_ = *mission.vehicle;
    for (std::size_t k = 0; k < target_index; ++k) {
      for (const TargetVariable& v : mission.targets[k].vary) {
        if (v.parameter.field != StageField::duration) continue;
        vehicle_->motion.at(v.parameter.stage_index).duration_s = stages.at(v.parameter.stage_index).duration_s;
      }
    }
  }
  for (const TargetVariable& v : target_.vary) varied_.push_back(MissionValue::stage(v.parameter, v.start));
  result_.residuals.assign(target_.goals.size(), std::numeric_limits<double>::quiet_NaN());
  for (const TargetGoal& goal : target_.goals) reads_injection_ = reads_injection_ || loader::goal_spec(goal.kind).reads_injection;
}

const TrialResult& TargetTrials::fly(const std::vector<double>& values) {
  set_varied(values);
  result_.failed_flight.reset();
  const std::string problem = set_values(stages_, vehicle_ ? &*vehicle_ : nullptr, varied_, RangeChecks::trial);
  if (!problem.empty()) return fail(Termination::parameter_out_of_range, out_of_range_text(target_, values, problem));
  const FlightOutcome outcome = flights_.fly(stages_, stored_.stage_index, target_.at_stage_index, stored_.start);
  if (outcome.termination != Termination::ok) {
    result_.failed_flight = outcome;
    return fail(outcome.termination, trial_failure_text(mission_, outcome));
  }
  const GoalPoint point = goal_point(mission_, flights_, outcome, reads_injection_);
  for (std::size_t i = 0; i < target_.goals.size(); ++i) {
    const TargetGoal& goal = target_.goals[i];
    result_.residuals[i] = goal_residual(goal.kind, loader::goal_spec(goal.kind).of(point), goal.value);
  }
  result_.failure.reset();
  result_.failure_reason.clear();
  log_.emplace_back();
  return result_;
}

const TrialResult& TargetTrials::fail(Termination termination, std::string reason) {
  result_.residuals.assign(target_.goals.size(), std::numeric_limits<double>::quiet_NaN());
  result_.failure = termination;
  result_.failure_reason = reason;
  log_.push_back({termination, std::move(reason)});
  return result_;
}

void TargetTrials::set_varied(const std::vector<double>& values) {
  for (std::size_t j = 0; j < varied_.size(); ++j) varied_[j].value = values[j];
}

TargetIterate TargetTrials::iterate(std::size_t trial, std::vector<double> values,
                                    std::vector<double> residuals) const {
  const Failure& failure = log_[trial - 1];
  return {std::move(values), std::move(residuals), failure.termination, failure.reason};
}

void TargetTrials::set_converged(const std::vector<double>& values, std::vector<StageSettings>& stages) {
  set_varied(values);
  set_values(stages, vehicle_ ? &*vehicle_ : nullptr, varied_, RangeChecks::none);
}

std::string values_text(const TargetSettings& target, const std::vector<double>& values) {
  std::string out;
  for (std::size_t j = 0; j < values.size(); ++j) {
    const char* unit = si_unit(target.vary[j].parameter.field);
    out += fmt::format("{}{} = {}{}{}", j ? ", " : "", target.vary[j].path, values[j], *unit ? " " : "", unit);
  }
  return out;
}

}  // namespace ascent
