// What a solve returns: a termination reason and everything measured on the way. The exit code,
// the one-line message and every output file derive from this; nothing else is returned.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "base/angle_of_attack_warning.h"
#include "base/injection_record.h"
#include "base/state_record.h"
#include "base/termination.h"
#include "settings/mission_settings.h"

namespace ascent {

// One trial of the secant method (solve/secant.h).
struct Iterate {
  double value = 0.0;     // the varied value, SI
  double residual = 0.0;  // goal quantity minus goal value, SI
};

// One iterate of a target, either method: a value per `vary` path, a residual per goal.
struct TargetIterate {
  std::vector<double> values;     // SI, in the order of `vary`
  std::vector<double> residuals;  // goal quantity minus goal value, SI, in the order of the goals;
                                  // NaN where the trial failed
  // A trial that failed: why (never ok), and the sentence that says what happened where. The
  // solver stepped back from it, or, the last trial of a failed target, stopped there.
  std::optional<Termination> failure;
  std::string failure_reason;
};

struct TargetResult {
  std::vector<std::string> vary_paths;  // as written, in order: one for the secant method
  bool several = false;            // `vary` was a list (Newton's method): the JSON shows lists
  std::vector<double> values;      // the last iterate, flown once more
  bool converged = false;
  std::vector<double> residuals;   // of `values`, in the order of the target's goals
  // The secant method: every trial flown, the two guesses first, failed ones included. Newton's
  // method: the accepted iterates, the start first, and every trial that failed where it was flown
  // (the Jacobian's and the line search's good trials are in the live log only).
  std::vector<TargetIterate> iterations;
};

// The paths a target varied, as messages show them: "burn1.tilt.amplitude" or
// "burn1.tilt.amplitude, burn2.tilt.amplitude".
std::string vary_text(const TargetResult& target);

struct StageEnd {
  std::string id;
  StateRecord end;
  std::optional<Injection> orbit;  // 3-D: the orbit of the flown inertial state at this end
};

// Where the ideal speed went, over the whole final flight (see physics/loss_budget.h).
struct LossBudget {
  double ideal_delta_v_m_s = 0.0;  // sum over burns of v_e ln(m0/m1), v_e = T_vac / mdot
  double gravity_loss_m_s = 0.0;
  double drag_loss_m_s = 0.0;
  double steering_loss_m_s = 0.0;
  double back_pressure_loss_m_s = 0.0;
  // 3-D only: the centrifugal term, the integral of v_rel . (omega x (omega x r)), so the budget
  // closes on the air-relative speed (the Coriolis force does no work on v_rel).
  std::optional<double> rotation_m_s;
  // 3-D with a wind: the integral of v_rel . (omega x w + dw/dt), the wind's own change along
  // the flight, so the budget still closes on the air-relative speed.
  std::optional<double> wind_m_s;
  double integrated_ideal_m_s = 0.0;  // the integral of T_vac / M: equals the sum to the RK4 error
  struct Burn {
    std::string stage;
    double ideal_delta_v_m_s = 0.0;
  };
  std::vector<Burn> burns;
};

// The largest value of a quantity over the final flight's mesh points, and where it occurred.
struct Peak {
  double value = 0.0;
  double time_s = 0.0;
  std::string stage;
};

struct FlightEvents {
  Peak max_dynamic_pressure_pa;
  Peak max_acceleration_g;  // |thrust + lift + drag| / M over g0 = 9.80665 m/s^2
  Peak max_q_alpha_pa_rad;
};

// One payload the capability search flew (solve/payload_capability.h).
struct CapabilityTrial {
  double payload_kg = 0.0;
  bool reached = false;          // every target converged and the condition held
  std::optional<double> margin;  // the condition's value less its minimum, SI; absent if the targets failed
  std::string reason;            // why it did not reach; empty when it did
};

// The payload capability: the largest payload shown to reach the goal, bracketed from above by
// the smallest shown not to; the rest of the Summary is the flight at `payload_kg`.
struct CapabilityResult {
  double payload_kg = 0.0;
  double not_reaching_kg = 0.0;
  double margin = 0.0;                  // at payload_kg, SI
  std::vector<CapabilityTrial> trials;  // in the order flown: the bracket's ends, then each bisection
};

// An optimisation's outcome (solve/optimize.h): the point reported, the optimum or, when no
// feasible one was found, the least infeasible point.
struct OptimizationVariable {
  std::string path;  // as written
  double value = 0.0, min = 0.0, max = 0.0;  // SI
  bool at_bound = false;  // within 1e-9 of the range [min, max] of min or max
  // At a bound, at the point reported: d(objective)/d(that bound), SI objective per SI unit.
  std::optional<double> multiplier;
};

struct OptimizationConstraint {
  std::string at;    // the stage id; empty for a flight limit
  std::string goal;  // the goal's key, or max_dynamic_pressure / max_acceleration
  double value = 0.0;      // the goal quantity (or the flight's maximum), SI
  double violation = 0.0;  // how far outside the constraint, SI; 0 when it holds exactly
  double tolerance = 0.0;  // the violation it may have, SI
  // d(objective)/d(the target or the active bound) at the point reported, SI objective per SI
  // unit; 0 where inactive (solve/optimality.h). NaN where not computed (no point with derivatives).
  double multiplier = 0.0;
  bool met() const { return violation <= tolerance; }
};

struct OptimizationResult {
  std::string status;          // "optimal", "not_optimal", "infeasible", "max_evaluations", "failed"
  std::string objective;       // "final_mass", "final_time", "payload", or the goal's key
  bool maximize = true;
  double objective_value = 0.0;  // SI
  int iterations = 0;            // the solver's major iterations
  int evaluations = 0;           // flights flown, the finite differences' included
  double seconds_per_flight = 0.0;  // not written into data files (not deterministic)
  // The first-order optimality of the point reported (solve/optimality.h); NaN without one.
  double kkt_residual = std::numeric_limits<double>::quiet_NaN();
  std::vector<OptimizationVariable> variables;
  std::vector<OptimizationConstraint> constraints;
};

// One step of an optimisation, for the live progress line.
struct OptimizationProgress {
  int iteration = 0;
  int evaluations = 0;
  double objective_value = 0.0;  // SI, of the latest point with its gradient
  double max_violation = 0.0;    // the largest violation over its tolerance (<= 1: every constraint met)
};

// Where a flight that hit the ground came down: the state of its ground-impact event (the contract's
// 3-D section). The planar model has a range, the 3-D one a point on the turning Earth.
struct Impact {
  double time_s = 0.0;     // from launch
  double speed_m_s = 0.0;  // air-relative, as every state's speed
  double range_m = 0.0;    // planar
  double latitude_rad = 0.0;   // 3-D: geocentric
  double longitude_rad = 0.0;  // 3-D: Earth-fixed, -pi to pi
};

// Closed-loop guidance's result (contract, "Closed-loop guidance"): the target, where it cut off
// and how far the flown orbit at cutoff (two-body elements of the flown state) lies from it.
struct GuidanceSummary {
  std::string law;
  std::string from;
  double target_perigee_altitude_m = 0.0;
  double target_apogee_altitude_m = 0.0;
  double target_inclination_rad = 0.0;
  std::string cutoff_stage;
  double cutoff_time_s = 0.0;
  int cycles = 0;
  double propellant_remaining_kg = 0.0;
  double perigee_error_m = 0.0;
  double apogee_error_m = 0.0;
  double inclination_error_rad = 0.0;
};

struct Summary {
  std::string mission;
  FlightModel flight_model = FlightModel::planar;  // rotating_earth: the 3-D keys are in every state
  Termination termination = Termination::ok;
  std::string reason;  // one sentence, empty when ok
  // Where a failed flight stopped; absent for failures that are not tied to a point of flight.
  std::optional<std::string> failed_stage;
  std::optional<double> failed_time_s;
  std::vector<TargetResult> targets;  // every target attempted, in order
  std::vector<StageEnd> stages;       // of the final flight, when it was flown (the stages it
                                      // completed, when it failed)
  std::optional<Impact> impact;       // a flight that failed by ground impact: where
  std::optional<StateRecord> final;   // end of the last stage of the final flight
  std::optional<LossBudget> budget;   // of the final flight
  std::optional<FlightEvents> events; // of the final flight
  std::vector<AngleOfAttackWarning> angle_of_attack_warnings;  // of the final flight, in time order
  // With a launch_site, of the final flight: one per launch azimuth, in the order given.
  std::vector<Injection> injections;
  std::optional<CapabilityResult> capability;  // with a capability block
  std::optional<OptimizationResult> optimization;  // with an optimize block
  std::optional<GuidanceSummary> guidance;  // a guided flight that cut off

  bool ok() const { return termination == Termination::ok; }
};

}  // namespace ascent
