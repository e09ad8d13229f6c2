// One case of a sweep, start to finish: its values written straight into a copy of the loaded
// mission (no YAML, no text), checked, solved with every target converged, turned into a row.
// Each worker thread owns one CaseRunner; its scratch mission and buffers are reused from case to
// case, so after the first case a case allocates only what the solve itself does (per trial,
// never per step).
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "settings/mission_settings.h"
#include "solve/set_values.h"
#include "solve/solve_mission.h"
#include "sweep/sweep_csv.h"
#include "sweep/sweep_plan.h"

namespace ascent::sweep {

// Thrown out of a case when the sweep is being stopped: the case is dropped, not a row.
class CaseAbandoned : public std::exception {
 public:
  const char* what() const noexcept override { return "case abandoned"; }
};

class CaseRunner {
 public:
  // `base` and `plan` must outlive the runner; `stop`, polled once per trial, abandons the case.
  CaseRunner(const MissionSettings& base, const SweepPlan& plan, const std::atomic<bool>& stop);

  // Solves case `case_number` (from 1): a flight that fails, a target that does not converge, a
  // value out of range and an exception of the solve all give a failed outcome.
  const CaseOutcome& solve(std::uint64_t case_number);

  // Solves the case and appends its CSV row to `row`. Throws CaseAbandoned.
  void append_row(std::uint64_t case_number, std::string& row);

  // The values and the outcome of the last case solved; the values one per --vary column, SI.
  const std::vector<double>& values() const { return values_; }
  const CaseOutcome& outcome() const { return outcome_; }

 private:
  const MissionSettings& base_;
  const SweepPlan& plan_;
  SolveObservers observers_;
  MissionSettings mission_;  // the scratch copy a case writes its values into
  std::vector<MissionValue> stage_values_;  // the case's values that set_values() writes
  std::vector<bool> through_set_values_;    // per column, decided once per sweep
  std::vector<double> values_;
  CaseOutcome outcome_;
};

}  // namespace ascent::sweep
