// The one trial pipeline of every solver that varies stage values to meet goals at the end of a
// stage: the secant and Newton targets (solve/secant_target.h, solve/newton_target.h), and an
// optimiser later. A trial writes its values into a scratch copy of the stages through
// set_values() (checked, and in the vehicle form derived again where a value requires it), flies
// from the stored state (the report's STORE) to the end of the goals' stage, and measures each
// goal's residual, or says why it failed. The solvers differ only in the values they try and in
// what they make of the results; the plan is built once per solve and the last trial's stage ends
// are kept for the final flight (solve/trial_flights.h).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "flight/flight_outcome.h"
#include "physics/state.h"
#include "settings/mission_settings.h"
#include "solve/set_values.h"
#include "solve/summary.h"
#include "solve/trial_flights.h"

namespace ascent {

// Where a target's trials start: the report's STORE, the state at the start of the first stage
// its values affect, flown with every earlier target's converged value in place.
struct StoredState {
  std::size_t stage_index = 0;
  FlightStart start;  // at launch until a target starts later
};

// What one trial gave.
struct TrialResult {
  std::vector<double> residuals;  // per goal, the goal quantity minus the goal value, SI; NaN when it failed
  std::optional<Termination> failure;  // why it failed (never ok); none: it flew
  std::string failure_reason;          // the sentence that says what happened where; empty when it flew
  std::optional<FlightOutcome> failed_flight;  // the flight that stopped early; none when a value was out of range

  bool flew() const { return !failure; }
};

// The trials of one target, flown one after another, and what each of them said.
class TargetTrials {
 public:
  // `mission` and `flights` must outlive this; `stages` are the solve's as the target starts.
  TargetTrials(const MissionSettings& mission, std::size_t target_index, const std::vector<StageSettings>& stages,
               const StoredState& stored, TrialFlights& flights);

  // Flies `values` (one per `vary` path, in its order, SI). The result is valid until the next fly().
  const TrialResult& fly(const std::vector<double>& values);

  std::size_t count() const { return log_.size(); }  // trials flown
  const TrialResult& last() const { return result_; }

  // The summary's iterate of trial `trial` (from 1, in the order flown): `values`, `residuals` and
  // that trial's failure, if it failed.
  TargetIterate iterate(std::size_t trial, std::vector<double> values, std::vector<double> residuals) const;

  // Writes the converged `values` into the solve's `stages` as every trial wrote them (flown as a
  // trial already, so they are in range and derivable).
  void set_converged(const std::vector<double>& values, std::vector<StageSettings>& stages);

  // The stages as the last trial wrote them.
  const std::vector<StageSettings>& stages() const { return stages_; }

 private:
  struct Failure {
    std::optional<Termination> termination;
    std::string reason;
  };
  const TrialResult& fail(Termination termination, std::string reason);
  void set_varied(const std::vector<double>& values);

  const MissionSettings& mission_;
  const TargetSettings& target_;
  StoredState stored_;
  TrialFlights& flights_;
  std::vector<StageSettings> stages_;  // the trial's copy
  // The mission's vehicle, its plan as written plus the durations earlier targets converged on: a
  // burn without a duration burns the propellant left in every trial, as in a sweep case.
  std::optional<VehicleSettings> vehicle_;
  std::vector<MissionValue> varied_;  // one per `vary` path, the trial's value in each
  bool reads_injection_ = false;  // a goal reads the injection: compute it per trial
  TrialResult result_;
  std::vector<Failure> log_;  // one per trial flown
};

// A goal's residual: the goal quantity `got` less its `value`, SI; for an angle on a circle
// (GoalSpec::circular) wrapped to (-pi, pi].
double goal_residual(GoalKind kind, double got, double value);

// "burn1.tilt.amplitude = -0.006 rad/s, burn2.tilt.amplitude = -0.007 rad/s": a target's values as
// its messages name them.
std::string values_text(const TargetSettings& target, const std::vector<double>& values);

}  // namespace ascent
