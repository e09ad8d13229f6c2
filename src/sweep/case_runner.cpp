#include "sweep/case_runner.h"

#include "base/interrupt.h"
#include "output/failure_message.h"
#include "solve/set_values.h"
#include "sweep/settings_path.h"

namespace ascent::sweep {

CaseRunner::CaseRunner(const MissionSettings& base, const SweepPlan& plan, const std::atomic<bool>& stop)
    : base_(base), plan_(plan), mission_(base) {
  for (const auto& column : plan_.columns) through_set_values_.push_back(mission_value(column.path, 0.0).has_value());
  observers_.on_trial = [&stop](const TrialEvent&) {
    if (stop.load(std::memory_order_relaxed)) throw CaseAbandoned();
  };
  // An optimise mission's case polls between the optimiser's iterations too.
  observers_.on_optimization_progress = [&stop](const OptimizationProgress&) {
    if (stop.load(std::memory_order_relaxed)) throw CaseAbandoned();
  };
  // A row needs the final state only: no trajectory rows, budget or events (the same states).
  observers_.final_flight_details = false;
  outcome_.orbit_columns = has_orbit_columns(base_);
}

const CaseOutcome& CaseRunner::solve(std::uint64_t case_number) {
  plan_.case_values(case_number, values_);
  mission_ = base_;  // assignment into the scratch copy reuses its storage
  outcome_.ok = false;
  outcome_.guidance.reset();
  outcome_.reason.clear();
  outcome_.target_values.clear();

  // The stage values and the vehicle's through set_values(), which derives the vehicle form's
  // stages again when one of them requires it (a case varies none of the values the derivation
  // overwrites); the rest, which no derivation reads, after.
  stage_values_.clear();
  for (std::size_t j = 0; j < plan_.columns.size(); ++j) {
    if (through_set_values_[j]) stage_values_.push_back(*mission_value(plan_.columns[j].path, values_[j]));
  }
  if (std::string problem = set_values(mission_, stage_values_, RangeChecks::none); !problem.empty()) {
    outcome_.reason = "the vehicle cannot fly: " + problem;
    return outcome_;
  }
  for (std::size_t j = 0; j < plan_.columns.size(); ++j) {
    if (!through_set_values_[j]) write_value(mission_, plan_.columns[j].path, values_[j]);
  }
  outcome_.reason = settings_out_of_range(mission_);
  if (!outcome_.reason.empty()) return outcome_;

  try {
    const Summary summary = solve_mission(mission_, observers_);
    if (!summary.ok()) {
      outcome_.reason = failure_description(summary);
      return outcome_;
    }
    result_values(summary, mission_, outcome_.target_values);
    outcome_.final = *summary.final;
    if (outcome_.orbit_columns) orbit_values(summary, outcome_);
    outcome_.guidance = summary.guidance;
    outcome_.ok = true;
  } catch (const CaseAbandoned&) {
    throw;
  } catch (const Interrupted&) {
    // A flight polls interrupts itself (base/interrupt.h): the case is dropped, not a failed row;
    // the pool's own poll stops the sweep.
    throw CaseAbandoned();
  } catch (const std::exception& error) {
    // A crash of one case is that case's failure; the sweep goes on.
    outcome_.reason = std::string("the solve stopped with an error: ") + error.what();
  }
  return outcome_;
}

void CaseRunner::append_row(std::uint64_t case_number, std::string& row) {
  solve(case_number);
  outcome_.guided = base_.guidance.has_value();
  append_sweep_row(row, case_number, values_, result_value_columns(base_), outcome_);
}

}  // namespace ascent::sweep
